/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::filtrationModel

Description
    What the filtering flow models ruth1D and cfd3D share: the filter
    (pressure difference and medium resistance, from <model>Props), the
    liquid (materialProperties), the liquid column of the batch filter
    (liquidColumn.H), the deposit analysed at the analysis cadence and the
    restart state of all of it in <time>/uniform/<model>.

    Cadence: the cake is analysed when analysisInterval has passed since
    the last analysis, and every step once the liquid surface is within two
    steps of the top of the beads on the medium (analysisDue()). A step
    ends with endStep(): the column drains at the filtrate velocity, the
    model writes its table row, and the run is finished when the surface
    would reach the deposit within the next step.

Usage
    \verbatim
    <model>Props
    {
        pressureDifference  60000;  // Pa
        mediumResistance    1e9;    // R_m, 1/m
        analysisInterval    1e-4;   // s, cake analysis cadence
        ...                         // the model's own entries
    }
    cakeAnalysisProps { ... }       // cakeState.H
    material { viscosity 1e-3; ... }  // materialProperties.H
    \endverbatim

SourceFiles
    filtrationModel.C

\*---------------------------------------------------------------------------*/

#ifndef filtrationModel_H
#define filtrationModel_H

#include "flowModel.H"
#include "cakeState.H"
#include "liquidColumn.H"
#include "materialProperties.H"

namespace Foam
{

class filtrationModel
:
    public flowModel
{
    //- Read <model>Props, with a clear error when it is missing
    static const dictionary& propsOf(const dictionary& dict, const word& modelName);

protected:

    // Settings

        const dictionary& props_;       // <model>Props
        const materialProperties& material_;
        scalar pressureDifference_;     // Pa
        scalar mediumResistance_;       // R_m, 1/m
        scalar analysisInterval_;       // s
        magDEM::DepositCakeSettings cakeSettings_;

    // Filtration state

        liquidColumn column_;
        scalar velocity_;               // superficial filtrate velocity, m/s
        scalar lastAnalysisTime_;
        bool finished_;
        cakeState cake_;

    //- The model's props and column; a continued run takes the filtrate
    //  velocity and the last cake analysis of its start state
    filtrationModel
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const word& modelName,
        bool descendingSurface
    );

    //- The cake analysis is due at this step of deltaT (the cadence)
    bool analysisDue(scalar deltaT) const;

    //- Analyse the deposit now
    void analyseCake(const magDEMCloud& cloud);

    //- (S16)-(S17): the Ruth law with the analysed cake, R_m + R_c in series
    scalar ruthVelocity() const;

    //- The end of a step: the column drains at the filtrate velocity, the
    //  model writes its row, the run finishes when no liquid is left
    void endStep(magDEMCloud& cloud, scalar deltaT);

    //- The model's row of its table for the step
    virtual void writeRow(const magDEMCloud& cloud) = 0;

    //- pressureDifference, mediumResistance and analysisInterval as used
    void writeFilterSettings(dictionary& props) const;

public:

    filtrationModel(const filtrationModel&) = delete;

    //- dp/(eta R_m): (S16) with no cake, the clean-medium filtrate velocity
    scalar characteristicSpeed() const override;

    bool finished() const override { return finished_; }

    scalar filtrateVelocity() const override { return velocity_; }
};

} // End namespace Foam

#endif
