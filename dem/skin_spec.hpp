#pragma once
// The skin of the atmospheric pressure Model, as a scene's [[models]] entry or a bending scene's [skin]
// table gives it: one parser for both. The skin radius is fixed, or re-solved at every update so that
// the skin keeps its initial length (inextensible, as HADES does), or from an elastic skin's EA and
// rest length.
#include <optional>
#include <string_view>
#include <vector>

#include "core/disk.hpp"
#include "dem/spec_writer.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

enum class SkinMode { fixed_radius, constant_length, elastic };

struct SkinSpec {
  double pressure_MPa = 0.1;
  double skin_radius_mm = 50;  // fixed radius, or the starting guess of the other modes
  SkinMode mode = SkinMode::fixed_radius;
  double axial_stiffness_N_per_mm = 0;         // elastic: EA per mm of depth
  std::optional<double> rest_length_mm;        // elastic: L0 ...
  std::optional<double> rest_length_fraction;  // ... or L0 as a fraction of the initial skin length
  // The skin is traced around the particles inflated by this much (mm): the line a bead chain's centres
  // follow, so that the APM and a bead chain of bead radius r_b are the same skin (data/bead_chain_apm.toml).
  double inflation_mm = 0;
  int update_interval = 1;      // steps between skin updates
  bool record_history = false;  // keep L and R_s of every update (16 B each)

  // `disks` inflated by inflation_mm.
  Packing inflated(Packing disks) const;
  // L0 of an elastic skin around `enclosed` (the initial packing); InputError if neither is given.
  double rest_length(const Packing& enclosed) const;
  void describe(SpecWriter& out) const;
};

// The keys read_skin accepts, for the caller's only_keys.
inline constexpr std::string_view skin_keys[] = {
    "pressure_MPa",   "skin_radius_mm",       "skin_radius_fraction", "skin_mode",       "axial_stiffness_N_per_mm",
    "rest_length_mm", "rest_length_fraction", "inflation_mm",         "update_interval", "record_history"};

// The skin radius a table gives: skin_radius_mm, or skin_radius_fraction times the mean radius of the
// particles it encloses, or (neither given) `default_fraction` times that radius; both given is an error.
// No absolute default: a skin radius is only meaningful against the particles' size.
double read_skin_radius(const io::TomlTable& table, double mean_particle_radius_mm, double default_fraction);

// `mean_particle_radius_mm`: of the particles the skin encloses, for the skin radius (read_skin_radius,
// default R_s = R_p).
SkinSpec read_skin(const io::TomlTable& table, double mean_particle_radius_mm, const SkinSpec& defaults = {},
                   double default_radius_fraction = 1.0);

}  // namespace vac::dem
