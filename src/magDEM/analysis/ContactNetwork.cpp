#include "magDEM/analysis/ContactNetwork.hpp"

#include "magDEM/forces/Contact.hpp"
#include "magDEM/scene/Simulation.hpp"

namespace magDEM {

ContactNetwork contactNetwork(const Simulation& simulation)
{
    ContactNetwork net;
    if (!simulation.settings().models.contact) return net;
    const Contact law(simulation.settings().contact);
    const Particles& p = simulation.particles();
    const NeighbourList& list = simulation.neighbourList();
    const bool rotation = simulation.settings().rotation;
    for (Index i = 0; i < p.size(); ++i) {
        const double ai = 0.5 * p.diameter[i];
        for (Index k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
            const Index j = list.neighbours()[k];
            const double aj = 0.5 * p.diameter[j];
            const Vec3 rij = simulation.domain().minimumImage(p.position[i] - p.position[j]);
            const double r = rij.norm();
            const double overlap = ai + aj - r;
            if (overlap <= 0.0) continue;
            const Vec3 n = rij / r;
            const Vec3 vContact = rotation ? Contact::contactPointVelocity(p.velocity[i], p.velocity[j],
                                                                           p.angularVelocity[i], p.angularVelocity[j],
                                                                           ai, aj, overlap, n)
                                           : Vec3(p.velocity[i] - p.velocity[j]);
            const double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
            Vec3 spring = list.history().empty() ? Vec3::Zero() : list.history()[k];
            const Contact::Parts f =
                law.forceParts(law.coefficients(ai, aj, meff), n, overlap, vContact, spring, 0.0);
            net.first.push_back(i);
            net.second.push_back(j);
            net.normal.push_back(f.normal);
            net.tangential.push_back(f.tangential);
        }
    }
    return net;
}

} // namespace magDEM
