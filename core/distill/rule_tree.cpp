#include "core/distill/rule_tree.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace samuel::core {

int gridBins(const AttributeTable& table, Attr a) {
    return AttributeTable::gridCount(table[a]);
}

int gridBin(const AttributeTable& table, Attr a, double v) {
    const AttributeInfo& info = table[a];
    const int m = AttributeTable::gridCount(info);
    int k = 0;
    while (k + 1 < m && AttributeTable::gridValue(info, k + 1) <= v) ++k;
    return k;
}

namespace {

// Weighted sums of both actions' labels over some states.
struct Sums {
    double w = 0;
    std::array<double, kActCount> wy{}, wy2{};
    void add(double weight, const std::array<double, kActCount>& y) {
        w += weight;
        for (std::size_t a = 0; a < kActCount; ++a) {
            wy[a] += weight * y[a];
            wy2[a] += weight * y[a] * y[a];
        }
    }
    void add(const Sums& o) {
        w += o.w;
        for (std::size_t a = 0; a < kActCount; ++a) {
            wy[a] += o.wy[a];
            wy2[a] += o.wy2[a];
        }
    }
    Sums minus(const Sums& o) const {
        Sums d = *this;
        d.w -= o.w;
        for (std::size_t a = 0; a < kActCount; ++a) {
            d.wy[a] -= o.wy[a];
            d.wy2[a] -= o.wy2[a];
        }
        return d;
    }
};

struct Node {
    GridBox box;
    std::vector<int> states;
    Sums sums;
    int attr = -1;  // the best split: attribute, cut bin, gain
    int cut = 0;
    double gain = 0;
};

// What one tree is fitted to: the states' bins, labels and weights, the actions its leaves
// set and each one's loss scale.
struct Fit {
    const AttributeTable& table;
    std::array<double, kActCount> scale{};  // 0: the tree does not set the action
    double minWeight;
    const std::vector<std::uint8_t>& bins;  // state i's bin of attribute a: bins[i * 12 + a]
    std::vector<std::array<double, kActCount>> y;
    std::vector<double> w;

    double value(const Sums& s, std::size_t a) const {
        return table.snap(static_cast<Act>(a), s.w > 0 ? s.wy[a] / s.w : 0);
    }
    // The weighted squared error of the states when the rule sets the snapped means.
    double loss(const Sums& s) const {
        double l = 0;
        for (std::size_t a = 0; a < kActCount; ++a) {
            if (scale[a] == 0) continue;
            const double c = value(s, a);
            l += scale[a] * std::max(0.0, s.wy2[a] - 2 * c * s.wy[a] + c * c * s.w);
        }
        return l;
    }
};

void findSplit(const Fit& f, Node& n) {
    n.attr = -1;
    n.gain = 0;
    const double parent = f.loss(n.sums);
    std::vector<Sums> hist;
    for (std::size_t a = 0; a < kAttrCount; ++a) {
        const int lo = n.box.lo[a], hi = n.box.hi[a];
        if (hi - lo < 2) continue;
        hist.assign(static_cast<std::size_t>(hi - lo), Sums{});
        for (int i : n.states) {
            const auto k = static_cast<std::size_t>(f.bins[std::size_t(i) * kAttrCount + a] - lo);
            hist[k].add(f.w[std::size_t(i)], f.y[std::size_t(i)]);
        }
        Sums left;
        for (int cut = lo + 1; cut < hi; ++cut) {
            left.add(hist[static_cast<std::size_t>(cut - 1 - lo)]);
            const Sums right = n.sums.minus(left);
            if (left.w < f.minWeight || right.w < f.minWeight) continue;
            const double gain = parent - f.loss(left) - f.loss(right);
            if (gain > n.gain + 1e-12) {
                n.gain = gain;
                n.attr = static_cast<int>(a);
                n.cut = cut;
            }
        }
    }
}

std::pair<Node, Node> split(const Fit& f, const Node& n) {
    Node left, right;
    left.box = right.box = n.box;
    const auto a = static_cast<std::size_t>(n.attr);
    left.box.hi[a] = right.box.lo[a] = n.cut;
    for (int i : n.states) {
        Node& side = f.bins[std::size_t(i) * kAttrCount + a] < n.cut ? left : right;
        side.states.push_back(i);
        side.sums.add(f.w[std::size_t(i)], f.y[std::size_t(i)]);
    }
    findSplit(f, left);
    findSplit(f, right);
    return {std::move(left), std::move(right)};
}

// Two boxes that differ in one attribute only, where they meet: their union is a box.
bool mergeable(const GridBox& a, const GridBox& b, GridBox& u) {
    int differ = -1;
    for (std::size_t k = 0; k < kAttrCount; ++k) {
        if (a.lo[k] == b.lo[k] && a.hi[k] == b.hi[k]) continue;
        if (differ >= 0 || (a.hi[k] != b.lo[k] && b.hi[k] != a.lo[k])) return false;
        differ = static_cast<int>(k);
    }
    if (differ < 0) return false;
    u = a;
    const auto k = static_cast<std::size_t>(differ);
    u.lo[k] = std::min(a.lo[k], b.lo[k]);
    u.hi[k] = std::max(a.hi[k], b.hi[k]);
    return true;
}

// Merges neighbours of one action with one value until none is left, first pair first.
std::vector<GrownRule> mergeNeighbours(std::vector<GrownRule> rules) {
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < rules.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < rules.size() && !merged; ++j) {
                GridBox u;
                if (rules[i].sets != rules[j].sets || rules[i].value != rules[j].value ||
                    !mergeable(rules[i].box, rules[j].box, u))
                    continue;
                rules[i].box = u;
                rules.erase(rules.begin() + static_cast<std::ptrdiff_t>(j));
                merged = true;
            }
    }
    return rules;
}

struct Tree {
    Fit fit;
    std::vector<Node> leaves;
};

std::vector<GrownRule> leafRules(const std::vector<Tree>& trees) {
    std::vector<GrownRule> out;
    for (const Tree& t : trees)
        for (const Node& n : t.leaves) {
            GrownRule g;
            g.box = n.box;
            for (std::size_t a = 0; a < kActCount; ++a) {
                g.sets[a] = t.fit.scale[a] > 0;
                g.value[a] = g.sets[a] ? t.fit.value(n.sums, a) : 0;
            }
            out.push_back(g);
        }
    return out;
}

bool regionOrder(const GrownRule& a, const GrownRule& b) {
    if (a.sets != b.sets) return a.sets > b.sets;  // speed first
    if (a.box.lo != b.box.lo) return a.box.lo < b.box.lo;
    return a.box.hi < b.box.hi;
}

Tree startTree(const std::vector<LabelledState>& states, const std::vector<std::uint8_t>& bins,
               const RuleTreeSettings& s, const AttributeTable& table,
               std::array<bool, kActCount> sets) {
    Tree t{Fit{table, {}, s.minWeight, bins, {}, {}}, {}};
    for (std::size_t a = 0; a < kActCount; ++a) {
        const auto act = static_cast<Act>(a);
        const double range = table[act].max - table[act].min;
        const double weight = act == Act::Speed ? s.speedWeight : 1.0;
        t.fit.scale[a] = sets[a] ? weight / (range * range) : 0;
    }
    Node root;
    for (std::size_t k = 0; k < kAttrCount; ++k)
        root.box.hi[k] = gridBins(table, static_cast<Attr>(k));
    for (std::size_t i = 0; i < states.size(); ++i) {
        const std::array<double, kActCount> y{states[i].label.speed, states[i].label.turn};
        t.fit.y.push_back(y);
        t.fit.w.push_back(states[i].weight);
        root.states.push_back(static_cast<int>(i));
        root.sums.add(states[i].weight, y);
    }
    findSplit(t.fit, root);
    t.leaves.push_back(std::move(root));
    return t;
}

}  // namespace

std::vector<GrownRule> growRules(const std::vector<LabelledState>& states,
                                 const RuleTreeSettings& settings, const AttributeTable& table) {
    std::vector<std::uint8_t> bins(states.size() * kAttrCount);
    for (std::size_t i = 0; i < states.size(); ++i)
        for (std::size_t a = 0; a < kAttrCount; ++a)
            bins[i * kAttrCount + a] = static_cast<std::uint8_t>(
                gridBin(table, static_cast<Attr>(a), states[i].sensors[a]));
    std::vector<Tree> trees;
    if (settings.joint) {
        trees.push_back(startTree(states, bins, settings, table, {true, true}));
    } else {
        trees.push_back(startTree(states, bins, settings, table, {true, false}));
        trees.push_back(startTree(states, bins, settings, table, {false, true}));
    }
    // Best first: the leaf whose split lowers the loss most; a split that would pass the
    // budget after merging is refused and the next best tried.
    for (;;) {
        Tree* best = nullptr;
        std::size_t at = 0;
        for (Tree& t : trees)
            for (std::size_t k = 0; k < t.leaves.size(); ++k)
                if (t.leaves[k].attr >= 0 && (!best || t.leaves[k].gain > best->leaves[at].gain)) {
                    best = &t;
                    at = k;
                }
        if (!best) break;
        auto [left, right] = split(best->fit, best->leaves[at]);
        Node parent = std::move(best->leaves[at]);
        best->leaves[at] = std::move(left);
        best->leaves.insert(best->leaves.begin() + static_cast<std::ptrdiff_t>(at) + 1,
                            std::move(right));
        if (static_cast<int>(mergeNeighbours(leafRules(trees)).size()) <= settings.rules) continue;
        best->leaves.erase(best->leaves.begin() + static_cast<std::ptrdiff_t>(at) + 1);
        best->leaves[at] = std::move(parent);
        best->leaves[at].attr = -1;  // refused: never tried again
    }
    std::vector<GrownRule> rules = mergeNeighbours(leafRules(trees));
    std::stable_sort(rules.begin(), rules.end(), regionOrder);
    return rules;
}

RuleSet rulesOf(const std::vector<GrownRule>& grown, const AttributeTable& table) {
    RuleSet rs;
    for (const GrownRule& g : grown) {
        Rule r;
        for (std::size_t k = 0; k < kAttrCount; ++k) {
            const auto a = static_cast<Attr>(k);
            const int m = gridBins(table, a);
            if (g.box.lo[k] == 0 && g.box.hi[k] == m) continue;
            Condition c;
            c.attr = a;
            c.lo = AttributeTable::gridValue(table[a], g.box.lo[k]);
            c.hi =
                g.box.hi[k] == m ? table[a].max : AttributeTable::gridValue(table[a], g.box.hi[k]);
            c.hiOpen = g.box.hi[k] < m;
            r.conditions.push_back(c);
        }
        r.sets = g.sets;
        r.value = g.value;
        r.op = "distilled";
        rs.rules.push_back(std::move(r));
    }
    return rs;
}

}  // namespace samuel::core
