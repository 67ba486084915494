// magDEM: basic types and physical constants (SI units throughout).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace magDEM {

using Vec3 = Eigen::Vector3d;
using Index = std::int32_t;      // particle index in the storage arrays
using ParticleId = std::int64_t; // stable particle identity (survives sorting)

namespace constants {
inline constexpr double pi = 3.14159265358979323846;
inline constexpr double mu0 = 1.25663706212e-6;        // vacuum permeability, T m/A
inline constexpr double epsilon0 = 8.8541878128e-12;   // vacuum permittivity, F/m
inline constexpr double boltzmann = 1.380649e-23;      // J/K
inline constexpr double elementaryCharge = 1.602176634e-19; // C
inline constexpr double avogadro = 6.02214076e23;      // 1/mol
} // namespace constants

} // namespace magDEM
