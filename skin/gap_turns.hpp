#pragma once
// The ends of a skin's gaps for its prestress alone, four gaps at a time where the processor has AVX2.
// A gap needs two square roots and five divisions (its direction, both ends' half-angle legs and their
// turns), which in one lane at a time kept the divider busy for most of a DEM's skin update.
#include "core/vec2.hpp"

namespace vac::detail {

// One gap's unit direction from -> to, and the turns (cos beta, sin beta) at its from and to ends.
struct GapTurns {
  Vec2 along, turn_from, turn_to;
};

// Gaps k = 0..3 join disk k to disk k + 1 of the arrays (centre x, y and radius, in the units of the legs;
// skin radius rs[k]). Writes out[0..3] with the bits of the scalar evaluation (skin_contact_turns and the
// direction v / |v|: each lane runs its operations in its order, none fused). False, with nothing
// written, where a lane needs what the scalar path alone does: a root of a product outside [2^-1000,
// 2^1000] (or NaN), a gap a skin arc cannot span, or one disk inside the other (its error names the
// gap). Call only where four_gap_turns_available().
bool four_gap_turns(const double* x, const double* y, const double* r, const double* rs, GapTurns* out);
bool four_gap_turns_available();

}  // namespace vac::detail
