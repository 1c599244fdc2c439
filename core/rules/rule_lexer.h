#pragma once
/// The rule language's tokens and lexer (internal to the parser, rule_text.cpp).

#include <string>
#include <string_view>
#include <vector>

#include "core/rules/rule_text.h"

namespace samuel::core::detail {

enum class Tok { Ident, Number, String, Punct, End };

struct Token {
    Tok kind = Tok::End;
    std::string text;
    double number = 0;
    bool bad = false;  ///< a Number token that does not read as a finite number
    int line = 1;
    int column = 1;
    std::size_t begin = 0;  ///< byte offsets of the token in the text, [begin, end)
    std::size_t end = 0;
};

/// Splits rule text into tokens; bad characters become diagnostics.
class Lexer {
public:
    explicit Lexer(std::string_view s, std::vector<Diagnostic>& d) : s_(s), diags_(d) {}

    std::vector<Token> run() {
        std::vector<Token> out;
        for (;;) {
            skipSpace();
            Token t;
            t.line = line_, t.column = col_;
            t.begin = t.end = pos_;
            if (pos_ >= s_.size()) {
                out.push_back(t);
                return out;
            }
            const char c = s_[pos_];
            if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
                while (pos_ < s_.size() &&
                       (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
                    t.text += advance();
                t.kind = Tok::Ident;
            } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' ||
                       ((c == '-' || c == '+') && pos_ + 1 < s_.size() &&
                        (std::isdigit(static_cast<unsigned char>(s_[pos_ + 1])) ||
                         s_[pos_ + 1] == '.'))) {
                lexNumber(t);
            } else if (c == '"') {
                advance();
                t.kind = Tok::String;
                bool closed = false;
                while (pos_ < s_.size() && s_[pos_] != '\n') {
                    const char ch = advance();
                    if (ch == '"') {
                        closed = true;
                        break;
                    }
                    if (ch == '\\' && pos_ < s_.size() && s_[pos_] != '\n') {
                        t.text += advance();
                        continue;
                    }
                    t.text += ch;
                }
                if (!closed) diags_.push_back({t.line, t.column, "unterminated string", false});
            } else if (c == '<' || c == '>') {
                t.text += advance();
                if (pos_ < s_.size() && s_[pos_] == '=') t.text += advance();
                t.kind = Tok::Punct;
            } else if (std::string_view("=[](),").find(c) != std::string_view::npos) {
                t.text += advance();
                t.kind = Tok::Punct;
            } else {
                std::string shown = std::isprint(static_cast<unsigned char>(c))
                                        ? std::string("'") + c + "'"
                                        : "byte " + std::to_string(static_cast<unsigned char>(c));
                diags_.push_back({t.line, t.column, "unexpected character " + shown, false});
                advance();
                continue;
            }
            t.end = pos_;
            out.push_back(std::move(t));
        }
    }

private:
    char advance() {
        const char c = s_[pos_++];
        if (c == '\n') {
            ++line_;
            col_ = 1;
        } else {
            ++col_;
        }
        return c;
    }
    void skipSpace() {
        while (pos_ < s_.size()) {
            const char c = s_[pos_];
            if (c == '#') {
                while (pos_ < s_.size() && s_[pos_] != '\n') advance();
            } else if (std::isspace(static_cast<unsigned char>(c))) {
                advance();
            } else {
                break;
            }
        }
    }
    void lexNumber(Token& t) {
        const std::size_t start = pos_;
        if (s_[pos_] == '-' || s_[pos_] == '+') advance();
        while (pos_ < s_.size() &&
               (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.' ||
                ((s_[pos_] == '-' || s_[pos_] == '+') &&
                 (s_[pos_ - 1] == 'e' || s_[pos_ - 1] == 'E'))))
            advance();
        t.text = std::string(s_.substr(start, pos_ - start));
        t.kind = Tok::Number;
        const char* b = t.text.data();
        const char* e = b + t.text.size();
        if (*b == '+') ++b;
        auto r = std::from_chars(b, e, t.number);
        // The parser reports a malformed number where it expected one.
        t.bad = r.ec != std::errc() || r.ptr != e || !std::isfinite(t.number);
    }

    std::string_view s_;
    std::vector<Diagnostic>& diags_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int col_ = 1;
};

/// True when t is the identifier kw, in any case.
inline bool keyword(const Token& t, std::string_view kw) {
    if (t.kind != Tok::Ident || t.text.size() != kw.size()) return false;
    for (std::size_t i = 0; i < kw.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(t.text[i])) != kw[i]) return false;
    return true;
}

}  // namespace samuel::core::detail
