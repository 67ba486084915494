#include "magDEM/core/Particles.hpp"

#include <algorithm>

namespace magDEM {

double sphereVolume(double d) { return constants::pi * d * d * d / 6.0; }

double Particles::meanDiameter() const
{
    // Summed in ascending order: the same bits whatever the storage order
    // (a restart reads the particles in the order of the written state,
    // and the contact force scale 'auto' depends on this mean).
    std::vector<double> ascending = diameter;
    std::sort(ascending.begin(), ascending.end());
    double sum = 0.0;
    for (double d : ascending) sum += d;
    return size() > 0 ? sum / size() : 0.0;
}

void Particles::reserve(Index n)
{
    id.reserve(n);
    position.reserve(n);
    velocity.reserve(n);
    force.reserve(n);
    angularVelocity.reserve(n);
    torque.reserve(n);
    diameter.reserve(n);
    mass.reserve(n);
    frozen.reserve(n);
}

Index Particles::add(const Vec3& x, double d, double rho, const Vec3& v)
{
    const Index index = size();
    id.push_back(nextId++);
    position.push_back(x);
    velocity.push_back(v);
    force.push_back(Vec3::Zero());
    angularVelocity.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    diameter.push_back(d);
    mass.push_back(rho * sphereVolume(d));
    frozen.push_back(0);
    return index;
}

void Particles::clearForces()
{
    for (auto& f : force) f.setZero();
}


void Particles::permute(const std::vector<Index>& order)
{
    permuteValues(id, order);
    permuteValues(position, order);
    permuteValues(velocity, order);
    permuteValues(force, order);
    permuteValues(angularVelocity, order);
    permuteValues(torque, order);
    permuteValues(diameter, order);
    permuteValues(mass, order);
    permuteValues(frozen, order);
}

} // namespace magDEM
