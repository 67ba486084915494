#include "magDEM/integrators/AdamsBashforthMoulton3.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace magDEM {

Vec3 AdamsBashforthMoulton3::acceleration(const Particles& p, const LinearDrag& drag, Index i)
{
    Vec3 f = p.force[i];
    if (drag.active()) f += drag.coefficient[i] * (drag.liquidVelocity[i] - p.velocity[i]);
    return f / p.mass[i];
}

void AdamsBashforthMoulton3::ensureSize(Index n)
{
    if (static_cast<Index>(x0_.size()) == n) return;
    x0_.assign(n, Vec3::Zero());
    for (auto& v : v_) v.assign(n, Vec3::Zero());
    for (auto& a : a_) a.assign(n, Vec3::Zero());
    stepsKnown_ = 0;
}

void AdamsBashforthMoulton3::beginStep(Particles& p, const LinearDrag& drag, double h)
{
    const Index n = p.size();
    ensureSize(n);
    if (stepsKnown_ == 0) {
        // a_n is not known yet: it is the force of the current state.
        for (Index i = 0; i < n; ++i) a_[0][i] = acceleration(p, drag, i);
        stepsKnown_ = 1;
    }
    for (Index i = 0; i < n; ++i) {
        x0_[i] = p.position[i];
        v_[0][i] = p.velocity[i];
        if (p.frozen[i]) continue;
        Vec3 dx, dv;
        if (stepsKnown_ >= 3) {
            dx = (h / 12.0) * (23.0 * v_[0][i] - 16.0 * v_[1][i] + 5.0 * v_[2][i]);
            dv = (h / 12.0) * (23.0 * a_[0][i] - 16.0 * a_[1][i] + 5.0 * a_[2][i]);
        } else if (stepsKnown_ == 2) {
            dx = (h / 2.0) * (3.0 * v_[0][i] - v_[1][i]);
            dv = (h / 2.0) * (3.0 * a_[0][i] - a_[1][i]);
        } else {
            dx = h * v_[0][i];
            dv = h * a_[0][i];
        }
        p.position[i] += dx;
        p.velocity[i] += dv;
    }
}

void AdamsBashforthMoulton3::endStep(Particles& p, const LinearDrag& drag, double h)
{
    const Index n = p.size();
    for (Index i = 0; i < n; ++i) {
        const Vec3 aNew = acceleration(p, drag, i);
        if (p.frozen[i]) {
            p.position[i] = x0_[i];
            p.velocity[i].setZero();
        } else if (stepsKnown_ >= 2) {
            p.velocity[i] = v_[0][i] + (h / 12.0) * (5.0 * aNew + 8.0 * a_[0][i] - a_[1][i]);
            p.position[i] = x0_[i] + (h / 12.0) * (5.0 * p.velocity[i] + 8.0 * v_[0][i] - v_[1][i]);
        } else {
            p.velocity[i] = v_[0][i] + (h / 2.0) * (aNew + a_[0][i]);
            p.position[i] = x0_[i] + (h / 2.0) * (p.velocity[i] + v_[0][i]);
        }
        a_[2][i] = a_[1][i];
        a_[1][i] = a_[0][i];
        a_[0][i] = aNew;
        v_[2][i] = v_[1][i];
        v_[1][i] = v_[0][i];
    }
    stepsKnown_ = std::min(stepsKnown_ + 1, 3);
}

void AdamsBashforthMoulton3::permute(const std::vector<Index>& order)
{
    if (x0_.empty()) return;
    permuteValues(x0_, order);
    for (auto& v : v_) permuteValues(v, order);
    for (auto& a : a_) permuteValues(a, order);
}

IntegratorHistory AdamsBashforthMoulton3::history() const
{
    if (x0_.empty()) return {};
    return {stepsKnown_, {x0_, v_[0], v_[1], v_[2], a_[0], a_[1], a_[2]}};
}

void AdamsBashforthMoulton3::setHistory(const IntegratorHistory& h)
{
    const auto& arrays = h.arrays;
    if (arrays.empty()) {
        x0_.clear(); // sized again, empty, at the next step
        stepsKnown_ = 0;
        return;
    }
    const bool fits = arrays.size() == 7 && h.stepsKnown >= 0 && h.stepsKnown <= 3
                      && std::all_of(arrays.begin(), arrays.end(), [&](const std::vector<Vec3>& a) {
                             return a.size() == arrays[0].size();
                         });
    if (!fits)
        throw std::invalid_argument("ABM3: the history must be 7 arrays of one size (x, 3 v, 3 a)"
                                    " and 0 to 3 known steps");
    x0_ = arrays[0];
    for (int k = 0; k < 3; ++k) {
        v_[k] = arrays[1 + k];
        a_[k] = arrays[4 + k];
    }
    stepsKnown_ = h.stepsKnown;
}

} // namespace magDEM
