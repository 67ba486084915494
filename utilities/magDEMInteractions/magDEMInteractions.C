/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Application
    magDEMInteractions

Description
    Prints the force audit of the case's DEM scene and writes the pair
    forces of two particles of the case's mean diameter against their
    surface gap, from minus the allowed overlap to the pair cut-off, to
    postProcessing/interactions/pairForces.csv:

        gap_m,vdW_N,doubleLayer_N,dipoleHeadToTail_N,dipoleSideBySide_N,contact_N

    Forces along the centre line, positive = repulsive, in N. Every law is
    evaluated whether or not the scene switches it on (the audit says which
    are on), so that the curves can be compared.

Usage
    magDEMInteractions [-B <tesla>] [-gradB <tesla per metre>]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "OFstream.H"
#include "readMagDEMSettings.H"
#include "flowModel.H"
#include "magDEMAdapter.H"

#include "magDEM/forces/Contact.hpp"
#include "magDEM/forces/Dipole.hpp"
#include "magDEM/forces/DoubleLayer.hpp"
#include "magDEM/forces/VanDerWaals.hpp"
#include "magDEM/magnetisation/MagnetisationFactory.hpp"
#include "magDEM/scene/ForceAudit.hpp"

#include <sstream>

namespace
{

// Gaps: linear through the allowed overlap, then geometric from a_0/10 to
// the cut-off so that the near-contact region is resolved.
Foam::scalarList sampleGaps(double overlap, double minimumGap, double largestGap)
{
    Foam::DynamicList<Foam::scalar> gaps;
    const int nOverlap = 20, nGap = 300;
    for (int k = 0; k <= nOverlap; ++k) gaps.append(overlap*(double(k)/nOverlap - 1.0));
    const double first = 0.1*minimumGap;
    for (int k = 0; k <= nGap; ++k)
    {
        gaps.append(first*std::pow(largestGap/first, double(k)/nGap));
    }
    return Foam::scalarList(std::move(gaps));
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Force audit and pair-force curves (DLVO + magnetic + contact) of the"
        " case's DEM scene; writes postProcessing/interactions/pairForces.csv"
    );
    argList::noParallel();
    argList::addOption("B", "tesla", "flux density overriding the case's");
    argList::addOption("gradB", "tesla per metre", "field gradient overriding the case's");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    IOdictionary dict
    (
        IOobject("magDEMProperties", runTime.constant(), mesh, IOobject::MUST_READ)
    );
    magDEM::SceneSettings s = magDEMInput::readSceneSettings(dict, mesh);
    if (args.found("B"))
    {
        s.field.fluxDensity = args.get<scalar>("B");
        if (!args.found("gradB"))
        {
            s.field.gradient = magDEMInput::referenceGradientPerTesla*s.field.fluxDensity;
        }
    }
    if (args.found("gradB")) s.field.gradient = args.get<scalar>("gradB");

    const magDEM::Particles particles = magDEMInput::readInitialParticles(dict, s, runTime.path());
    const double d = particles.meanDiameter();
    const double a = 0.5*d;

    // the audit of the solver: drag and cake load of the case's flow model
    const autoPtr<flowModel> flow(flowModel::New(mesh, dict));
    s.auditLiquidSpeed = flow->characteristicSpeed();
    s.auditCakePressure = flow->cakePressure(particles.size(), d);
    magDEMInput::resolveAutomaticForceModels(s, particles);
    const magDEM::ForceAudit audit = magDEMAdapter::guarded(dict, "audit the forces", [&]
    {
        s.contact.forceScale = magDEM::resolveForceScale(s, d, particles.size());
        return magDEM::auditForces(s, d, particles.size());
    });
    std::ostringstream table;
    audit.print(table);
    Info<< table.str().c_str() << endl;

    const magDEM::VanDerWaals vdw(s.pairLaw<magDEM::VanDerWaals>().params);
    const magDEM::DoubleLayer dl(s.pairLaw<magDEM::DoubleLayer>().params);
    const magDEM::Dipole dipole;
    const magDEM::Contact contact(s.contact);
    const double moment = magDEM::Dipole::moment
    (
        d, s.solidDensity, s.dipoleMagnetisationFraction*audit.massMagnetisation
    );
    const double mass = s.solidDensity*magDEM::sphereVolume(d);
    const magDEM::Vec3 along = s.field.direction;
    const magDEM::Vec3 across = along.unitOrthogonal();

    const fileName dir(runTime.path()/"postProcessing"/"interactions");
    mkDir(dir);
    OFstream csv(dir/"pairForces.csv");
    csv.precision(10);
    csv << "gap_m,vdW_N,doubleLayer_N,dipoleHeadToTail_N,dipoleSideBySide_N,contact_N" << nl;

    const double overlap = contact.allowedOverlap(a, a);
    for (const scalar gap : sampleGaps(overlap, s.pairLaw<magDEM::VanDerWaals>().params.minimumGap, audit.cutoff - d))
    {
        const double r = d + gap;
        magDEM::Vec3 history = magDEM::Vec3::Zero();
        const double contactForce = gap < 0
            ? contact.force(along, -gap, magDEM::Vec3::Zero(), 0.5*mass, a, a, history, 0.0).dot(along)
            : 0.0;
        csv << gap << ','
            << vdw.radialForce(r, a, a) << ','
            << dl.radialForce(r, a, a) << ','
            << dipole.forceAligned(r*along, moment, moment, along).dot(along) << ','
            << dipole.forceAligned(r*across, moment, moment, along).dot(across) << ','
            << contactForce << nl;
    }
    Info<< "Wrote " << csv.name() << nl << "End" << nl << endl;
    return 0;
}
