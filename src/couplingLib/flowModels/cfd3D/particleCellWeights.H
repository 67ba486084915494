/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::cfd3DCoupling::particleCellWeights

Description
    The volume weights that tie particles to mesh cells in flowModel cfd3D
    (doc/theory/cfd3D.md, (D2)):

        w_ic = |B_i ∩ c| / sum_c' |B_i ∩ c'|,     sum_c w_ic = 1,

    B_i the sphere of particle i, the overlaps exact (magDEM
    sphereBoxOverlap), through the periodic images along the periodic
    axes of the grid; the part of a sphere below the filter medium or above
    the top of the mesh is left out of the normalisation, and a particle
    pushed entirely out of the mesh (a contact overlap) goes to the nearest
    cell.

    The same weights prorate the particle drag to the cells (scatter) and
    give each particle the volume mean of a cell field (gather); scatter and
    gather are transposes of each other, so that the momentum the liquid
    loses is the momentum the particles gain to round-off.
    In a parallel run the weights are those of the processor's owned and
    ghost beads (every bead overlapping its cells is one of them;
    doc/theory/parallel.md) and a processor keeps the entries of its own
    cells (the voxels of other processors' cells map to -1), normalised by
    the whole sphere; gather gives this processor's part of the mean, which
    the caller sums over the processors holding a copy of the bead
    (magDEMCloud::sumOverCopies). The voxel entries hold the same weights on
    the grid of the whole mesh, the cells of all processors alike (the
    self-induced velocity, selfInducedVelocity.H).

SourceFiles
    particleCellWeights.C

\*---------------------------------------------------------------------------*/

#ifndef cfd3DCoupling_particleCellWeights_H
#define cfd3DCoupling_particleCellWeights_H

#include "labelList.H"
#include "scalarField.H"
#include "vectorField.H"

#include "magDEM/analysis/VoxelGrid.hpp"
#include "magDEM/core/Particles.hpp"

#include <vector>

namespace Foam
{
namespace cfd3DCoupling
{

class particleCellWeights
{
    //- Entries of particle i: [offset_[i], offset_[i+1])
    std::vector<label> offset_;
    std::vector<label> cell_;
    std::vector<scalar> weight_;

    //- Entries of particle i on the whole grid: [voxelOffset_[i], voxelOffset_[i+1])
    std::vector<label> voxelOffset_;
    std::vector<label> voxel_;
    std::vector<scalar> voxelWeight_;

    //- An entry in a voxel, kept as a cell when the cell is this processor's
    void addEntry(label voxel, label cell, scalar volume);

public:

    //- The weights of the particles on the grid of the mesh
    void build
    (
        const magDEM::Particles& particles,
        const magDEM::VoxelGrid& grid,
        const labelList& meshCellOfVoxel
    );

    label nParticles() const { return label(offset_.size()) - 1; }

    //- The voxel entries of particle i, k in [voxelBegin(i), voxelEnd(i))
    label voxelBegin(label i) const { return voxelOffset_[i]; }
    label voxelEnd(label i) const { return voxelOffset_[i + 1]; }
    label voxel(label k) const { return voxel_[k]; }
    scalar voxelWeight(label k) const { return voxelWeight_[k]; }

    //- sum_c w_ic f_c for every particle, over this processor's cells
    template<class Type>
    List<Type> gather(const UList<Type>& cellValues) const
    {
        List<Type> result(nParticles(), Zero);
        for (label i = 0; i < nParticles(); ++i)
        {
            for (label k = offset_[i]; k < offset_[i + 1]; ++k)
            {
                result[i] += weight_[k]*cellValues[cell_[k]];
            }
        }
        return result;
    }

    //- cellValues_c += sum_i w_ic q_i
    template<class Type>
    void scatter(const UList<Type>& particleValues, UList<Type>& cellValues) const
    {
        for (label i = 0; i < nParticles(); ++i)
        {
            for (label k = offset_[i]; k < offset_[i + 1]; ++k)
            {
                cellValues[cell_[k]] += weight_[k]*particleValues[i];
            }
        }
    }
};

} // End namespace cfd3DCoupling
} // End namespace Foam

#endif
