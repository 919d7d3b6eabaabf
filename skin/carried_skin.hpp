#pragma once
// What a DEM carries between skin updates of one packing that moves (dem/models/pressure_model.cpp).
#include <cstddef>
#include <cstdint>

#include "core/disk.hpp"
#include "skin/connectivity.hpp"
#include "skin/skin.hpp"

namespace vac {

namespace detail {
struct CarriedSkinAccess;
}

// The connectivity certificate, and the last fresh walk with a displacement under which a bound proves
// that every one of its choices would be made again (skin/walk_certificate.hpp). While no disk is
// further than that from where that walk saw it, and the radii, R_s and the scale are the same, the
// topology is carried over, turned to begin where a fresh walk begins, and only evaluated: the skin of a
// fresh trace, to the last bit, without the walk. Its state is the skin's own (skin/compute.cpp and
// skin/carried.cpp keep its invariants); a caller reads the counters and may seed the certificate.
class CarriedSkin {
public:
  // Seeds the connectivity certificate from pairs the caller knows to be near (a DEM's contact
  // candidates, disk indices < n) while it has none: a trace trusts it only where it proves the cluster.
  // True where it was seeded.
  bool seed_connectivity(std::size_t n, const std::uint32_t* first, const std::uint32_t* second, std::size_t pairs);
  std::size_t fresh_walks() const { return state_.fresh_walks; }
  std::size_t carried_walks() const { return state_.carried_walks; }
  std::size_t recorded_walks() const { return state_.recorded_walks; }
  std::size_t connectivity_searches() const { return state_.connectivity.searches; }
  std::size_t connectivity_reuses() const { return state_.connectivity.reuses; }
  // Whether an evaluation has finished (skin_length_of_last then answers).
  bool has_evaluated() const { return state_.has_evaluated; }

private:
  friend struct detail::CarriedSkinAccess;
  struct State {
    ConnectivityCertificate connectivity;
    Packing seen;                        // the scaled disks of the last fresh walk (empty: nothing to carry)
    double factor = 0, skin_radius = 0;  // its scale (mm per length) and R_s in those lengths
    double holds_within = 0;             // the displacement, in those lengths
    SkinTopology topology;
    std::size_t fresh_walks = 0, carried_walks = 0;
    // A fresh walk that records its bounds costs about a quarter more. Where a recorded walk was never
    // carried (no bound, or the packing moves further than it between updates), the next 1, 2, 4 .. 32
    // fresh walks record none; one carried update ends that.
    std::size_t recorded_walks = 0, carried_since_record = 0, records_to_skip = 0, record_backoff = 0;
    bool last_walk_recorded = false;
    Packing scratch;  // the scaled copy's storage, kept between updates
    // The last evaluation, for its length on demand (skin_length_of_last): its topology, R_s and scale;
    // scratch holds its disks. False until an evaluation has finished.
    SkinTopology evaluated;
    double evaluated_radius = 0, evaluated_factor = 0;
    bool has_evaluated = false;
  };
  State state_;
};

namespace detail {
// The skin's own access to a CarriedSkin's state (skin/compute.cpp, skin/carried.cpp).
struct CarriedSkinAccess {
  using State = CarriedSkin::State;
  static CarriedSkin::State& of(CarriedSkin& c) { return c.state_; }
  static const CarriedSkin::State& of(const CarriedSkin& c) { return c.state_; }
};
}  // namespace detail

}  // namespace vac
