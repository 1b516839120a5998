// Physical constants used by the sintering law (CODATA 2018 exact values).
#pragma once

namespace sinter {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBoltzmann = 1.380649e-23;   // J/K
constexpr double kAvogadro = 6.02214076e23;    // 1/mol
constexpr double kGasConstant = kAvogadro * kBoltzmann;  // J/(mol K)

}  // namespace sinter
