// Host units of the mock hydrocode: CTH's cgs with temperature in eV (ver_abi.h, A5). The host
// keeps its own few factors here; it never uses the library's unit module.
#pragma once

namespace ver::hydro {

inline constexpr double kKelvinPerEv = 11604.51812;               // K per eV
inline constexpr double kCmPerSPerKmPerS = 1e5;                   // cm/s per km/s
inline constexpr double kDynPerGPa = 1e10;                        // dyn/cm2 per GPa
inline constexpr double kRoomTemperature = 293.0 / kKelvinPerEv;  // 293 K in eV

}  // namespace ver::hydro
