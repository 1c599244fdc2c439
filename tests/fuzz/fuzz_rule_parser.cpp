// libFuzzer entry: any bytes must parse to a result (errors allowed), never crash, and a
// successful parse must round-trip through the printer.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/rules/rule_text.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace samuel::core;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const ParseResult r = parseRuleSet(text);
    for (const auto& d : r.diagnostics)
        if (d.line < 0 || d.column < 0 || d.message.empty()) std::abort();
    if (r.ok()) {
        const ParseResult again = parseRuleSet(printRuleSet(r.ruleSet));
        if (!again.ok() || !(again.ruleSet == r.ruleSet)) std::abort();
    }
    return 0;
}
