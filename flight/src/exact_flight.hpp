#pragma once
// The exact flight of an order (docs/bounds.md, section 5, "Exact"): refine's flight with each leg's duration free.
// Leg k (from the visit of sequence[k] to the next) keeps its pieces of constant acceleration, now each T_k / M_k
// long; the positions, velocities, accelerations and the T_k are solved together by Ipopt for min sum T_k under the
// limits (|a_xy| <= a_h per piece, |v_xy| <= v_h per joint, the vertical ones as bounds) and the neighbourhoods. A
// piece's speed is linear in time, so the limits at its joints bound it everywhere: every solution is feasible for
// the continuous limits, once slowed by its last excess.
#include <optional>
#include <vector>

#include "flight.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/system/deadline.hpp"

namespace survplan {

/// The fastest flight with location sequence[k] seen at joint visit[k] and each leg's pieces as in `start`, found
/// from `start` (refine's flight, or any start: Ipopt needs no feasible one), adding Ipopt's iterations to
/// `iterations`. None when Ipopt fails or the deadline ends it first.
std::optional<Flight> exact_flight(const Problem& problem, const std::vector<std::size_t>& sequence,
                                   const Flight& start, const std::vector<int>& visit, const Deadline& deadline,
                                   int& iterations);

/// `f` with each piece cut into `parts` pieces of the same acceleration: the same flight, finer to optimise.
Flight split_pieces(const Flight& f, std::vector<int>& visit, int parts);

}  // namespace survplan
