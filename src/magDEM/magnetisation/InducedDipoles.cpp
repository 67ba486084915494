#include "magDEM/magnetisation/InducedDipoles.hpp"

#include "magDEM/forces/Dipole.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace magDEM {

void checkInducedDipoleSettings(const InducedDipoleSettings& settings)
{
    if (!(settings.tolerance > 0.0 && settings.tolerance < 1.0)) {
        std::ostringstream msg;
        msg << "magDEM: magnetisation/tolerance = " << settings.tolerance
            << " is not the relative change (I3) of a converged solve; expected a value in (0, 1), e.g. 1e-8";
        throw std::invalid_argument(msg.str());
    }
    if (settings.maxIterations < 1)
        throw std::invalid_argument("magDEM: magnetisation/maxIterations = " + std::to_string(settings.maxIterations)
                                    + "; expected an integer >= 1, e.g. 100");
}

InducedDipoleSolver::InducedDipoleSolver(const MagnetisationLaw& law, double solidDensity, double dipoleFraction,
                                         const Vec3& appliedField, const InducedDipoleSettings& settings)
    : law_(law), solidDensity_(solidDensity), dipoleFraction_(dipoleFraction), appliedField_(appliedField),
      settings_(settings)
{
    checkInducedDipoleSettings(settings_);
}

Vec3 InducedDipoleSolver::moment(double diameter, const Vec3& B) const
{
    const double b = B.norm();
    if (b == 0.0) return Vec3::Zero(); // superparamagnetic: no field, no moment
    const double m = Dipole::moment(diameter, solidDensity_, dipoleFraction_ * law_.massMagnetisation(b));
    return (m / b) * B;
}

std::vector<InducedDipoleSolver::FieldPair> InducedDipoleSolver::pairsInReach(const Scene& scene) const
{
    const Particles& p = scene.particles;
    const auto& offsets = scene.list.offsets();
    const auto& neighbours = scene.list.neighbours();
    std::vector<FieldPair> pairs;
    for (Index i = 0; i < scene.owned; ++i) {
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbours[k];
            const Vec3 rij = scene.domain.minimumImage(p.position[i] - p.position[j]);
            const double r = rij.norm();
            const double reach = scene.cutoffFactor * 0.5 * (p.diameter[i] + p.diameter[j]);
            if (r < reach) pairs.push_back({i, j, rij / r, Dipole::muOver4Pi / (r * r * r)});
        }
    }
    return pairs;
}

void InducedDipoleSolver::localFields(const std::vector<FieldPair>& pairs, const std::vector<Vec3>& moments,
                                      std::vector<Vec3>& fields) const
{
    // The ghosts' sums miss their pairs with other ghosts: only the owned ones are used.
    fields.assign(moments.size(), appliedField_);
    for (const FieldPair& pair : pairs) {
        // (I1) both ways (the sign of n cancels)
        fields[pair.i] += Dipole::fieldAlong(pair.n, pair.scale, moments[pair.j]);
        fields[pair.j] += Dipole::fieldAlong(pair.n, pair.scale, moments[pair.i]);
    }
}

InducedSolveReport InducedDipoleSolver::solve(const Scene& scene, std::vector<Vec3>& moments,
                                              Communicator& communicator, const GhostCopy& copyToGhosts) const
{
    if (moments.size() != static_cast<std::size_t>(scene.particles.size()))
        throw std::invalid_argument("magDEM: InducedDipoleSolver::solve needs one moment per particle");
    const std::vector<FieldPair> pairs = pairsInReach(scene);
    std::vector<Vec3> fields;
    InducedSolveReport report;
    for (report.iterations = 1; report.iterations <= settings_.maxIterations; ++report.iterations) {
        localFields(pairs, moments, fields);
        double change = 0.0, largest = 0.0;
        for (Index i = 0; i < scene.owned; ++i) {
            const Vec3 m = moment(scene.particles.diameter[i], fields[i]);
            change = std::max(change, (m - moments[i]).norm());
            largest = std::max(largest, m.norm());
            moments[i] = m;
        }
        change = communicator.max(change);
        largest = communicator.max(largest);
        copyToGhosts(moments);
        report.residual = largest > 0.0 ? change / largest : 0.0; // (I3)
        if (report.residual <= settings_.tolerance) return report;
    }
    std::ostringstream msg;
    msg << "magDEM: the induced dipoles did not converge in magnetisation/maxIterations = "
        << settings_.maxIterations << " fixed-point iterations (residual " << report.residual
        << " > magnetisation/tolerance = " << settings_.tolerance
        << "); raise maxIterations, or the beads' susceptibility is too large for the fixed point"
           " (doc/models/inducedDipoles.md, convergence)";
    throw std::runtime_error(msg.str());
}

} // namespace magDEM
