/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::cfd3DCoupling::selfInducedVelocity

Description
    The correction of the drag of flowModel cfd3D for the velocity a bead
    induces in its own cells (doc/theory/cfd3D.md, (D26)-(D30)).

    - (D26) The lattice Green's function G(delta) of the steady scheme
      (D9)-(D11) on the periodic lattice of the mesh's cells, by its Fourier
      sum, tabulated once for the cell offsets |delta_a| <= 2: the velocity
      of a cell at offset delta per unit force per unit liquid mass in
      another, a symmetric tensor [s].
    - (D27) The self-mobility of bead i along its slip direction s,
      m_i = s.(sum_cc' w_ic w_ic' G(c' - c)).s / (rho V_c), screened by the
      bed part of the drag of the other beads within one cell of its cells
      (D28).
    - (D29) The drag coefficient seen against the sampled velocity:
      beta_i -> max(beta_0/(1 - m_i beta_0), beta_i), beta_0 = 3 pi eta d_i
      the lone-bead (Stokes) part of the law (loneBeadDragCoefficient).

    One coefficient serves the liquid (D7)-(D8) and the bead (D13), so the
    exchange (D14) stays exact.

SourceFiles
    selfInducedVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef cfd3DCoupling_selfInducedVelocity_H
#define cfd3DCoupling_selfInducedVelocity_H

#include "List.H"
#include "symmTensor.H"
#include "vector.H"
#include "particleCellWeights.H"

#include "magDEM/analysis/VoxelGrid.hpp"
#include "magDEM/core/Particles.hpp"

namespace Foam
{
namespace cfd3DCoupling
{

//- The lone-bead part of the drag law (D3), its f = 1 (Stokes) limit, kg/s
scalar loneBeadDragCoefficient(scalar viscosity, scalar diameter);

class selfInducedVelocity
{
    //- Largest cell offset per axis of the table of G
    static constexpr label reach_ = 2;
    static constexpr label width_ = 2*reach_ + 1;

    magDEM::VoxelGrid grid_;

    //- G(delta) of (D26), delta in [-reach, reach]^3, s
    List<symmTensor> green_;

    //- Beads left uncorrected in the last correct(): m beta_0 >= 1 or
    //  cells beyond the reach of the table
    label uncorrected_;

    const symmTensor& green(label dx, label dy, label dz) const
    {
        return green_[((dz + reach_)*width_ + dy + reach_)*width_ + dx + reach_];
    }

    //- The Fourier sum of (D26) over the wavenumbers of this processor
    void sumLattice(scalar nu);

    //- m_i beta_0 of (D27)-(D28) along the unit vector s, or a value >= 1
    //  when the bead reaches beyond the table. The screening (D28) only
    //  lowers it: when the unscreened lone-bead coefficient of (D29) is at
    //  most keepAbove, (D29) keeps beta_i whatever the screening, and the
    //  unscreened value is returned
    scalar mobilityTimesDrag
    (
        const particleCellWeights& weights, label i, const magDEM::Vec3& position,
        const vector& s, const std::vector<scalar>& bedDragOfVoxel, scalar ownBedDrag,
        scalar loneDrag, scalar liquidMassOfCell, scalar keepAbove
    ) const;

public:

    //- The table of G for the grid of the mesh, liquid of kinematic
    //  viscosity nu [m^2/s]
    selfInducedVelocity(const magDEM::VoxelGrid& grid, scalar nu);

    //- c_a = 3 pi nu l G_aa(0) / V of (D21) for the forced cell along axis
    //  a, l = V^(1/3): the lattice constant of this mesh
    vector latticeConstant(scalar nu) const;

    //- (D29) for the first `owned` beads: beta_i against the sampled
    //  velocity, given the law's beta_i and the slip u_i - v_i (its
    //  direction sets s). The screening (D28) sums the owned beads' bed
    //  drag of all processors when distributed (the ghosts' entries are
    //  left to the caller)
    void correct
    (
        const magDEM::Particles& particles, label owned, bool distributed,
        const particleCellWeights& weights, const UList<vector>& slip,
        scalar viscosity, scalar liquidDensity, UList<scalar>& beta
    );

    label nUncorrected() const { return uncorrected_; }
};

} // End namespace cfd3DCoupling
} // End namespace Foam

#endif
