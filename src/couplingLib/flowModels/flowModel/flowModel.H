/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::flowModel

Description
    Run-time selectable model of the liquid flow that the particles feel:
    - none   : quiescent liquid (free-suspension scenes)
    - ruth1D : uniform filtrate velocity from the Ruth law (S16)
    - cfd3D  : volume-averaged flow through the cake (OpenFOAM solve)

    Selected by the entry \c flowModel of constant/magDEMProperties.

Usage
    \verbatim
    flowModel   none;
    \endverbatim

SourceFiles
    flowModel.C
    flowModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef flowModel_H
#define flowModel_H

#include "fvMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class flowModel
{
protected:

    const fvMesh& mesh_;
    const dictionary& dict_;

public:

    TypeName("flowModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        flowModel,
        dictionary,
        (const fvMesh& mesh, const dictionary& dict),
        (mesh, dict)
    );

    flowModel(const fvMesh& mesh, const dictionary& dict);

    //- Select the model named by the entry 'flowModel' of dict
    static autoPtr<flowModel> New(const fvMesh& mesh, const dictionary& dict);

    virtual ~flowModel() = default;

    //- Superficial liquid velocity far from the particles [m/s]
    virtual vector superficialVelocity() const = 0;

    //- Advance the liquid over the current time step
    virtual void evolve() = 0;
};

} // End namespace Foam

#endif
