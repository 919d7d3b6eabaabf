#pragma once
// The proof that a packing's inflated disks are one cluster, kept between traces (skin/trace.cpp).
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace vac {

// A proof, kept between traces of a packing that moves (the DEM's skin updates), that its inflated disks
// are one cluster: the N - 1 edges of a spanning tree of "inflated disks i and j overlap". A trace given
// one re-checks those edges at its own inflation, O(N) with no grid, and when all still overlap skips the
// component search (a third of a trace); otherwise it searches and keeps the new tree. It decides only
// whether the search runs, never what the walk does, so the topology (and every force) is the one a
// trace without it finds. One thing it does not re-check: two disks at one centre that are not joined by
// a tree edge (a fresh trace refuses them; in a DEM the contacts keep centres apart).
struct ConnectivityCertificate {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::size_t searches = 0, reuses = 0;  // how often the search ran and was spared
};
// A certificate to try, from pairs of disks the caller already knows to be near (a DEM's contact
// candidates, disk indices < n): a spanning forest of them. A trace trusts it only where every edge is an
// overlap at its own inflation and there are n - 1 of them, else it searches; so the first trace of a DEM
// packing in contact spares its search too (about half of a first update).
ConnectivityCertificate connectivity_certificate_from_pairs(std::size_t n, const std::uint32_t* first,
                                                            const std::uint32_t* second, std::size_t pairs);

}  // namespace vac
