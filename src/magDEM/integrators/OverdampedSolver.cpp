#include "magDEM/integrators/OverdampedSolver.hpp"

#include <cmath>

namespace magDEM {

namespace {
// M_c r of (O2) with a = k_N + eta_N/dt, b = k_T + eta_T/dt.
Vec3 contactBlockTimes(const NetworkContact& c, double dt, const Vec3& r)
{
    const double along = c.normalStiffness + c.normalDamping / dt;
    const double across = c.tangentialStiffness + c.tangentialDamping / dt;
    return across * r + ((along - across) * c.normal.dot(r)) * c.normal;
}

Eigen::Matrix3d contactBlock(const NetworkContact& c, double dt)
{
    const double along = c.normalStiffness + c.normalDamping / dt;
    const double across = c.tangentialStiffness + c.tangentialDamping / dt;
    return across * Eigen::Matrix3d::Identity() + (along - across) * c.normal * c.normal.transpose();
}

double dot(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    double s = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) s += a[k].dot(b[k]);
    return s;
}
} // namespace

void OverdampedSolver::multiply(const std::vector<Vec3>& x, std::vector<Vec3>& y) const
{
    const auto& beta = *beta_;
    for (std::size_t k = 0; k < x.size(); ++k) y[k] = (beta[k] / dt_) * x[k];
    for (const NetworkContact& c : *contacts_) {
        if (c.j == NetworkContact::wall) {
            y[c.i] += contactBlockTimes(c, dt_, x[c.i]);
        } else {
            const Vec3 f = contactBlockTimes(c, dt_, x[c.i] - x[c.j]);
            y[c.i] += f;
            y[c.j] -= f;
        }
    }
    const auto& frozen = *frozen_;
    for (std::size_t k = 0; k < x.size(); ++k)
        if (frozen[k]) y[k].setZero();
}

void OverdampedSolver::precondition(const std::vector<Vec3>& r, std::vector<Vec3>& z) const
{
    for (std::size_t k = 0; k < r.size(); ++k) z[k] = blockInverse_[k] * r[k];
}

bool OverdampedSolver::solve(const std::vector<double>& beta, const std::vector<unsigned char>& frozen,
                             const std::vector<Vec3>& b, const std::vector<NetworkContact>& contacts,
                             double dt, std::vector<Vec3>& dx)
{
    beta_ = &beta;
    frozen_ = &frozen;
    contacts_ = &contacts;
    dt_ = dt;
    const std::size_t n = b.size();
    rhs_ = b;
    std::vector<Eigen::Matrix3d> block(n);
    for (std::size_t k = 0; k < n; ++k) block[k] = (beta[k] / dt) * Eigen::Matrix3d::Identity();
    for (const NetworkContact& c : contacts) {
        const Eigen::Matrix3d m = contactBlock(c, dt);
        block[c.i] += m;
        if (c.j == NetworkContact::wall)
            rhs_[c.i] += m * (dt * c.wallVelocity); // the wall's prescribed displacement
        else
            block[c.j] += m;
    }
    blockInverse_.resize(n);
    for (std::size_t k = 0; k < n; ++k)
        blockInverse_[k] = frozen[k] ? Eigen::Matrix3d::Zero() : Eigen::Matrix3d(block[k].inverse());
    for (std::size_t k = 0; k < n; ++k) {
        if (frozen[k]) {
            dx[k].setZero();
            rhs_[k].setZero();
        }
    }
    r_.resize(n);
    z_.resize(n);
    p_.resize(n);
    q_.resize(n);
    multiply(dx, q_);
    for (std::size_t k = 0; k < n; ++k) r_[k] = rhs_[k] - q_[k];
    const double rhs2 = dot(rhs_, rhs_);
    if (rhs2 == 0.0) { // nothing moves
        for (Vec3& d : dx) d.setZero();
        iterations_ = 0;
        return true;
    }
    const double goal2 = tolerance * tolerance * rhs2;
    precondition(r_, z_);
    p_ = z_;
    double rz = dot(r_, z_);
    const int maxIterations = static_cast<int>(std::max<std::size_t>(200, 3 * n));
    for (iterations_ = 0; iterations_ < maxIterations; ++iterations_) {
        const double r2 = dot(r_, r_);
        if (!std::isfinite(r2)) return false;
        if (r2 <= goal2) return true;
        multiply(p_, q_);
        const double alpha = rz / dot(p_, q_);
        for (std::size_t k = 0; k < n; ++k) {
            dx[k] += alpha * p_[k];
            r_[k] -= alpha * q_[k];
        }
        precondition(r_, z_);
        const double rzNext = dot(r_, z_);
        const double ratio = rzNext / rz;
        rz = rzNext;
        for (std::size_t k = 0; k < n; ++k) p_[k] = z_[k] + ratio * p_[k];
    }
    return dot(r_, r_) <= goal2;
}

} // namespace magDEM
