#include "magDEM/core/Particles.hpp"

namespace magDEM {

double sphereVolume(double d) { return constants::pi * d * d * d / 6.0; }

void Particles::reserve(Index n)
{
    id.reserve(n);
    position.reserve(n);
    velocity.reserve(n);
    force.reserve(n);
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
    diameter.push_back(d);
    mass.push_back(rho * sphereVolume(d));
    frozen.push_back(0);
    return index;
}

void Particles::clearForces()
{
    for (auto& f : force) f.setZero();
}

namespace {
template <class T>
void applyOrder(std::vector<T>& values, const std::vector<Index>& order)
{
    std::vector<T> sorted;
    sorted.reserve(values.size());
    for (Index k : order) sorted.push_back(values[k]);
    values.swap(sorted);
}
} // namespace

void Particles::permute(const std::vector<Index>& order)
{
    applyOrder(id, order);
    applyOrder(position, order);
    applyOrder(velocity, order);
    applyOrder(force, order);
    applyOrder(diameter, order);
    applyOrder(mass, order);
    applyOrder(frozen, order);
}

} // namespace magDEM
