#include "magDEM/integrators/OverdampedSolver.hpp"

#include <algorithm>
#include <cmath>

namespace magDEM {

namespace {
// M_c r of (O2): along n the normal coefficient, across it the tangential.
Vec3 blockTimes(const Vec3& n, double along, double across, const Vec3& r)
{
    return across * r + ((along - across) * n.dot(r)) * n;
}

Eigen::Matrix3d block(const Vec3& n, double along, double across)
{
    return across * Eigen::Matrix3d::Identity() + (along - across) * n * n.transpose();
}

double dot(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    double s = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) s += a[k].dot(b[k]);
    return s;
}
} // namespace

void OverdampedSolver::collectCouplings(const std::vector<unsigned char>& frozen, const std::vector<Vec3>& b,
                                        const std::vector<NetworkContact>& contacts,
                                        const std::vector<double>& beta, double dt)
{
    const Index n = static_cast<Index>(b.size());
    local_.assign(n, -1);
    bead_.clear();
    const auto enter = [&](Index i) {
        if (frozen[i] || local_[i] >= 0) return;
        local_[i] = static_cast<Index>(bead_.size());
        bead_.push_back(i);
    };
    for (const NetworkContact& c : contacts) {
        enter(c.i);
        if (c.j != NetworkContact::wall) enter(c.j);
    }
    const std::size_t m = bead_.size();
    diagonal_.resize(m);
    rhs_.resize(m);
    std::vector<Eigen::Matrix3d> diagonalBlock(m);
    for (std::size_t k = 0; k < m; ++k) {
        diagonal_[k] = beta[bead_[k]] / dt;
        diagonalBlock[k] = diagonal_[k] * Eigen::Matrix3d::Identity();
        rhs_[k] = b[bead_[k]];
    }
    couplings_.clear();
    for (const NetworkContact& c : contacts) {
        const double along = c.normalStiffness + c.normalDamping / dt;
        const double across = c.tangentialStiffness + c.tangentialDamping / dt;
        Index i = local_[c.i], j = c.j == NetworkContact::wall ? -1 : local_[c.j];
        Vec3 normal = c.normal;
        Vec3 prescribed = c.j == NetworkContact::wall ? Vec3(dt * c.wallVelocity) : Vec3::Zero();
        if (i < 0) { // i frozen: the contact holds j against a fixed bead
            std::swap(i, j);
            normal = -normal;
        }
        if (i < 0) continue; // both frozen
        const Eigen::Matrix3d m3 = block(normal, along, across);
        diagonalBlock[i] += m3;
        if (j >= 0) diagonalBlock[j] += m3;
        else rhs_[i] += m3 * prescribed; // a wall's (or a frozen bead's) prescribed displacement
        couplings_.push_back({i, j, normal, along, across});
    }
    blockInverse_.resize(m);
    for (std::size_t k = 0; k < m; ++k) blockInverse_[k] = diagonalBlock[k].inverse();
}

void OverdampedSolver::multiply(const std::vector<Vec3>& x, std::vector<Vec3>& y) const
{
    for (std::size_t k = 0; k < x.size(); ++k) y[k] = diagonal_[k] * x[k];
    for (const Coupling& c : couplings_) {
        if (c.j < 0) {
            y[c.i] += blockTimes(c.normal, c.along, c.across, x[c.i]);
        } else {
            const Vec3 f = blockTimes(c.normal, c.along, c.across, x[c.i] - x[c.j]);
            y[c.i] += f;
            y[c.j] -= f;
        }
    }
}

bool OverdampedSolver::conjugateGradients(std::vector<Vec3>& x)
{
    const std::size_t m = x.size();
    const double rhs2 = dot(rhs_, rhs_);
    iterations_ = 0;
    if (rhs2 == 0.0) {
        for (Vec3& v : x) v.setZero();
        return true;
    }
    const double goal2 = tolerance * tolerance * rhs2;
    r_.resize(m);
    z_.resize(m);
    q_.resize(m);
    multiply(x, q_);
    for (std::size_t k = 0; k < m; ++k) r_[k] = rhs_[k] - q_[k];
    for (std::size_t k = 0; k < m; ++k) z_[k] = blockInverse_[k] * r_[k];
    p_ = z_;
    double rz = dot(r_, z_);
    const int maxIterations = static_cast<int>(std::max<std::size_t>(200, 3 * m));
    for (; iterations_ < maxIterations; ++iterations_) {
        const double r2 = dot(r_, r_);
        if (!std::isfinite(r2)) return false;
        if (r2 <= goal2) return true;
        multiply(p_, q_);
        const double alpha = rz / dot(p_, q_);
        double rzNext = 0.0;
        for (std::size_t k = 0; k < m; ++k) {
            x[k] += alpha * p_[k];
            r_[k] -= alpha * q_[k];
            z_[k] = blockInverse_[k] * r_[k];
            rzNext += r_[k].dot(z_[k]);
        }
        const double ratio = rzNext / rz;
        rz = rzNext;
        for (std::size_t k = 0; k < m; ++k) p_[k] = z_[k] + ratio * p_[k];
    }
    return dot(r_, r_) <= goal2;
}

bool OverdampedSolver::solve(const std::vector<double>& beta, const std::vector<unsigned char>& frozen,
                             const std::vector<Vec3>& b, const std::vector<NetworkContact>& contacts,
                             double dt, std::vector<Vec3>& dx)
{
    collectCouplings(frozen, b, contacts, beta, dt);
    for (std::size_t i = 0; i < b.size(); ++i) // free beads: exact; frozen: at rest
        if (local_[i] < 0) dx[i] = frozen[i] ? Vec3::Zero() : Vec3((dt / beta[i]) * b[i]);
    x_.resize(bead_.size());
    for (std::size_t k = 0; k < bead_.size(); ++k) x_[k] = dx[bead_[k]];
    const bool converged = conjugateGradients(x_);
    for (std::size_t k = 0; k < bead_.size(); ++k) dx[bead_[k]] = x_[k];
    return converged;
}

} // namespace magDEM
