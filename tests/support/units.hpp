#pragma once
// Values the tests share, in the toolkit's units (mm, N, s; mass in t per mm of depth).

namespace vac::test {

inline constexpr double water_density_t_per_mm3 = 1000e-12;  // 1000 kg/m^3

}  // namespace vac::test
