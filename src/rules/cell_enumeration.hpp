// The law of a value computed from one integer cell alone (analysis/integer_cells.hpp), by
// evaluating the value's original code at each integer the cell can take: a cell c = floor(x)
// of moments (m, v) per component takes k - 1, k, k + 1 (k the integer nearest m) with the
// probabilities that match m and v, which is exact where the cell takes at most two integers
// (x within a unit of its mean), the usual case at pixel scale. Only the components the value
// reads are enumerated; the others are held at k. Gaussian rules cannot carry a
// hash of the cell: its tiny variance near a cell edge, times a hash's gain, became a uniform law
// several pixels into the cell (docs/rules.md, "Functions of an integer cell").
//
// A value on both a cell of x and x's fraction (value noise: the cell's corner hashes mixed by
// fract(x)) is smooth on each piece between two edges of the cells but jumps across them; it is
// integrated piece by piece instead: a two-point Gauss rule of x's Gaussian on each of the three
// pieces per component nearest x's mean (docs/rules.md, "Values of a cell and its fraction").
#pragma once

#include "analysis/integer_cells.hpp"
#include "rules/emitter.hpp"
#include "rules/rule_table.hpp"

#include <functional>
#include <map>
#include <optional>
#include <unordered_map>

namespace blc::rules {

class CellEnumeration {
public:
    explicit CellEnumeration(const analysis::IntegerCells& cells) : cells_(cells) {}

    // The moments of `value` (of cell `cell`) from the cell's law, where the law lies on three
    // integers per component, and `gaussian` (its rule's) where it spreads wider; from the law
    // alone if `alone` (some value of the cell has no rule), its probabilities renormalised
    // where it spreads wider. No linear part.
    Moments moments(Emitter& e, const Values& values, ir::Id value, ir::Id cell,
                    const Moments& gaussian, bool alone);

    // The moments of `value`, on a cell and the fraction of `source`, from the pieces where
    // every component of the source spreads over at most half a cell (a standard deviation),
    // and `gaussian` where it spreads wider; from the pieces alone if `alone`. No linear part.
    Moments pieceMoments(Emitter& e, const Values& values, ir::Id value, ir::Id source,
                         const Moments& gaussian, bool alone);

private:
    struct Law {
        std::vector<ir::Id> points;   // the cell's value at each point (float or vector)
        std::vector<ir::Id> weights;  // each point's probability (float)
        ir::Id onThreeIntegers = 0;   // bool: every component's law fits k - 1, k, k + 1
    };
    // The law of the components `read` of `cell` (bit i: component i).
    const Law& law(Emitter& e, const Values& values, ir::Id cell, std::uint32_t read);
    // A copy of `value`'s original instruction where its cell takes the value `point`.
    ir::Id at(Emitter& e, const Values& values, ir::Id value, ir::Id cell, ir::Id point);

    struct Pieces {
        std::vector<ir::Id> points;   // the source's value at each node (float or vec2)
        std::vector<ir::Id> weights;  // each node's probability, the pieces' total made 1
        // Per node, the first node of its pieces, where a value of the cells alone is computed.
        std::vector<std::size_t> pieceStart;
        std::size_t middle = 0;  // the first node of the pieces that hold the mean
        ir::Id narrow = 0;       // bool: every component's standard deviation is at most 1/2
    };
    const Pieces& pieces(Emitter& e, const Values& values, ir::Id source);
    ir::Id atNode(Emitter& e, const Values& values, ir::Id value, ir::Id source, std::size_t node);

    // mean and variance of `value` of `type` from its values at weighted points, about the
    // value at `middle`: a large value of small spread keeps its variance, and a point of
    // probability 0 adds nothing, even an infinite value.
    Moments weighted(Emitter& e, ir::Id type, const std::vector<ir::Id>& weights,
                     std::size_t middle, const std::function<ir::Id(std::size_t)>& valueAt);
    // A copy of `value`'s original instruction with its operands given by `operandAt`.
    ir::Id copy(Emitter& e, const Values& values, ir::Id value,
                const std::function<ir::Id(ir::Id)>& operandAt);

    const analysis::IntegerCells& cells_;
    std::optional<ir::DecorationCopier> decorations_;       // for the copies, made on the first
    std::map<std::pair<ir::Id, std::uint32_t>, Law> laws_;  // by (cell, components read)
    std::map<std::pair<ir::Id, ir::Id>, ir::Id> copies_;    // (value, point) -> its copy
    std::map<ir::Id, Pieces> pieces_;
    std::map<std::pair<ir::Id, std::size_t>, ir::Id> nodeCopies_;  // (value, node) -> its copy
};

}  // namespace blc::rules
