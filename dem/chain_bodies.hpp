#pragma once
#include <cstddef>

namespace vac::dem {

// Bodies a Model brought after the scene's particles: a bead chain's beads, [first, first + count), in
// order along a closed chain. The contact Model gives their contacts the chain's own friction; the
// contact list leaves out pairs of beads at most `joined_neighbours` apart along the chain (joined by
// the chain's springs, and overlapping or touching at rest).
struct ChainBodies {
  std::size_t first = 0, count = 0;
  std::size_t joined_neighbours = 1;
  double friction = 0;  // mu of bead contacts
  bool contains(std::size_t i) const { return i >= first && i < first + count; }
  // i < j, both beads: joined when their distance along the closed chain is at most joined_neighbours.
  bool joined(std::size_t i, std::size_t j) const {
    const std::size_t d = j - i;
    return d <= joined_neighbours || count - d <= joined_neighbours;
  }
};

}  // namespace vac::dem
