#pragma once
// What every TPG test asks of a graph, judged by the double-precision reference checker
// independently of the backend that built it: the safety invariant (graph.hpp) on every pair of
// phases that can co-occur, and executions under random delays.
#include <cstdint>

#include "armada/tpg/graph.hpp"
#include "support/reference_checker.hpp"

namespace armada {

// Float rounding of the SIMD kernels near contact (metres).
inline constexpr double kTpgRounding = 1e-6;

// Every pair of phases of different robots that can co-occur: the robot pair's reference
// clearance at `samples` x `samples` states along the two segments (ends included) is at least
// -kTpgRounding. Pairs whose segments are far apart are passed over by a bounding test in double
// precision. Returns how many pairs were sampled (so that a test can check it did work).
std::size_t expect_invariant(test::ReferenceChecker& ref, const Tpg& graph,
                             int samples = 4);

// One execution with random per-robot delays that respects the edges: each robot moves from a
// node toward the next only once every source of that next node has been reached, at a random
// speed, pausing at random. Returns the smallest robot-robot reference clearance over every
// tick's composite state, and counts the ticks.
double random_execution_clearance(test::ReferenceChecker& ref, const Tpg& graph,
                                  std::uint64_t seed, std::size_t* ticks = nullptr);

// The composite configuration of robot r's node c for every r (robots past their last node
// stay there).
std::vector<double> composite_of(const Scene& scene, const Tpg& graph,
                                 const std::vector<int>& nodes);

}  // namespace armada
