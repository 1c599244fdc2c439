#pragma once
/// The numbers of a rule set's text as genes for polish (spec §6a): every interval bound and
/// action value, each on its attribute's grid, numbers equal across rules linked as one gene.
/// Candidates are written back by replacing number tokens in the original text, so structure,
/// rule order, protection words and comments stay exactly as written.

#include <string>
#include <string_view>
#include <vector>

#include "core/learn/ga/settings.h"
#include "core/rules/attributes.h"

namespace samuel::core {

/// One number token of the text: where it stands and whose grid it lives on.
struct NumberSlot {
    std::size_t begin = 0;  ///< byte offsets of the token, [begin, end)
    std::size_t end = 0;
    AttributeInfo info{};   ///< the attribute's or action's range and grid
    int pairWith = -1;      ///< for a bound of `in [lo, hi]`: the slot of the other bound
    int gene = -1;          ///< which gene sets it; -1: none, the number stays as written
    double sign = 1;        ///< the token is sign × the gene's value (-1: a mirror image)
    double input = 0;       ///< the number as written
    bool wrapping = false;  ///< for the lo of a bearing `in [lo, hi]` written with lo > hi
    /// Which bound of its condition the number is: -1 lower (`>`, `>=`, an interval's lo), +1
    /// upper (`<`, `<=`, an interval's hi), 0 both (`=`) or an action's value.
    int side = 0;
    bool open = false;  ///< the bound is exclusive (`<`, `>`, `(`, `)`)
};

/// One gene: a value on its grid, and the tokens it writes.
struct NumberGene {
    AttributeInfo info{};
    double value = 0;       ///< the value in the input text
    std::vector<int> uses;  ///< indices into NumberGenes::numberSlots()
};

/// The genes of one rule-set text.
class NumberGenes {
public:
    /// Finds the numbers of every rule of `text` (statistics after WITH are not genes), linked
    /// as `linking` says; with mirror links a bearing or turn of 0 is its own mirror image and
    /// stays 0. Throws std::runtime_error when the text does not parse.
    NumberGenes(std::string text, GeneLinking linking,
                const AttributeTable& table = defaultAttributes());

    const std::vector<NumberGene>& genes() const { return genes_; }
    /// Every number token, in text order (not `slots`: a Qt macro where tests include this).
    const std::vector<NumberSlot>& numberSlots() const { return slots_; }
    const std::string& text() const { return text_; }
    /// The input's values in grid steps: the point the search starts from.
    std::vector<double> start() const;
    /// Each gene's value of a point x in grid steps, snapped to its grid and clamped to range.
    std::vector<double> snapped(const std::vector<double>& x) const;
    /// The text with every gene's number replaced by the snapped value of x; `in [lo, hi]`
    /// pairs are written in order (lo <= hi), so an interval never turns into a wrapping one,
    /// and a wrapping bearing interval stays wrapping (lo >= hi). Every condition stays
    /// satisfiable: an exclusive bound that would meet its other bound (`in [a, a)`, `< min`,
    /// `> max`) is moved one grid step apart, so the text always parses. `repaired`, when
    /// given, receives the number of conditions so moved. x must have one value per gene.
    std::string textOf(const std::vector<double>& x, int* repaired = nullptr) const;

private:
    std::string text_;
    std::vector<NumberSlot> slots_;
    std::vector<NumberGene> genes_;
};

}  // namespace samuel::core
