// magDEM: what a pair law acting across a gap (van der Waals, double layer,
// dipole, ...) provides, and what the pair loop hands it.
//
// A pair law is one header defining a struct L with
//
//     static constexpr const char* name;        // in forceModels, and <name>Props
//     static constexpr const char* auditLabel;  // its row of the force audit
//     struct Params { ... };                    // defaults: the reference scene
//     template <class P, class Visit>           // P: Params or const Params
//     static void visitParameters(P& params, Visit&& visit);
//         // visit(entry, member, lowest, highest) for every user setting:
//         // the dictionary reader and the settings echo both come from it
//     explicit L(const Params&);                // throws std::invalid_argument
//     Evaluator evaluator(const PairScene&) const;
//         // what the pair loop calls, bound to the scene's per-bead data;
//         // it has one of
//         //     double radialForce(double r, double ai, double aj) const;
//         //         central: the force on i along n = rij / r, > 0 repulsive
//         //     Vec3 pairForce(const PairGeometry&) const;
//         //         any direction (e.g. moments not along rij)
//     static double auditForce(const Params&, const AuditScene&, double r);
//         // |F| between two beads of the audit's diameter at centre distance r
//
// and one row in PairLawRegistry.hpp. The pair loop (PairKernel.hpp) runs
// each active law once per block of pairs, the force breakdown and the force
// audit, the dictionary reader and the settings echo loop over the registry.
// doc/ARCHITECTURE.md ("Add a pair law") walks through adding one.
#pragma once

#include "magDEM/core/Types.hpp"

#include <type_traits>
#include <utility>
#include <vector>

namespace magDEM {

// One pair within reach as the pair loop sees it: rij = x_i - x_j (minimum
// image), r = |rij| and its inverse, the radii, and the storage indices.
struct PairGeometry {
    const Vec3& rij;
    double r, invR;
    double ai, aj;
    Index i, j;
};

// The per-bead data of the scene a law may read besides its parameters,
// valid for one force evaluation: the dipole moments (magnitude, A m^2, all
// along `momentDirection`), and for a monodisperse scene the prefactor
// Dipole::pairPrefactor of every pair; with induced dipoles the moment
// vectors instead (A m^2, any direction; moment and the rest unused).
struct PairScene {
    const std::vector<double>* moment = nullptr;
    Vec3 momentDirection = Vec3::UnitZ();
    bool monodisperse = false;
    double uniformDipolePrefactor = 0.0;
    const std::vector<Vec3>* momentVector = nullptr;
};

// What the force audit knows of the scene: two beads of `diameter` [m],
// the density, the magnetisation that the dipoles carry (M_eff [A m^2/kg])
// and the field direction.
struct AuditScene {
    double diameter = 0.0;
    double solidDensity = 0.0;
    double dipoleMagnetisation = 0.0;
    Vec3 fieldDirection = Vec3::UnitZ();
};

template <class Evaluator, class = void>
struct IsCentralLaw : std::false_type {};
template <class Evaluator>
struct IsCentralLaw<Evaluator, std::void_t<decltype(std::declval<const Evaluator&>().radialForce(0.0, 0.0, 0.0))>>
    : std::true_type {};

// The force of a law's evaluator on i of the pair (either kind).
template <class Evaluator>
Vec3 pairForceOf(const Evaluator& law, const PairGeometry& g)
{
    if constexpr (IsCentralLaw<Evaluator>::value)
        return (law.radialForce(g.r, g.ai, g.aj) / g.r) * g.rij;
    else
        return law.pairForce(g);
}

} // namespace magDEM
