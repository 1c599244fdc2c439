// libFuzzer entry for polish's genes: for any rule set that parses, every point the search may
// propose (the bytes after the first NUL, as signed steps per gene) is written back as a rule set
// that parses again (issue #37: an emptied interval once crashed polish).
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/learn/polish/polish_genes.h"
#include "core/rules/rule_text.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace samuel::core;
    const std::string_view all(reinterpret_cast<const char*>(data), size);
    const std::size_t cut = std::min(all.find('\0'), all.size());
    const std::string text(all.substr(0, cut));
    if (!parseRuleSet(text).ok()) return 0;
    const std::string_view moves = all.substr(std::min(cut + 1, all.size()));
    for (GeneLinking l : {GeneLinking::Equal, GeneLinking::Mirror, GeneLinking::None}) {
        const NumberGenes g(text, l);
        std::vector<double> x = g.start();
        for (std::size_t i = 0; i < x.size() && !moves.empty(); ++i)
            x[i] += double(static_cast<std::int8_t>(moves[i % moves.size()])) / 8;
        if (!parseRuleSet(g.textOf(x)).ok()) std::abort();
    }
    return 0;
}
