#include "progressReport.H"
#include "magDEMCloud.H"
#include "dictionaryChecks.H"

#include "magDEM/integrators/Integrator.hpp"

#include <algorithm>
#include <cmath>

namespace
{

// The active rows of the audit, largest at contact first
std::vector<magDEM::AuditRow> dominantForces(const magDEM::ForceAudit& audit)
{
    std::vector<magDEM::AuditRow> rows;
    for (const magDEM::AuditRow& row : audit.rows)
    {
        if (row.active) rows.push_back(row);
    }
    std::stable_sort
    (
        rows.begin(), rows.end(),
        [](const magDEM::AuditRow& a, const magDEM::AuditRow& b)
        {
            return a.atContact > b.atContact;
        }
    );
    return rows;
}

} // End anonymous namespace


Foam::progressReport::progressReport(const Time& runTime)
:
    time_(runTime),
    byWallTime_(true),
    interval_(10),
    startTime_(runTime.value()),
    startSteps_(0),
    wallStart_(clock::now()),
    lastReportWall_(0),
    stepsSinceReport_(0),
    couplingSteps_(0)
{
    const dictionary& dict = runTime.controlDict();
    byWallTime_ = magDEMInput::checkedWord
    (
        dict, "progressControl", {"clockTime", "timeStep"}, "clockTime"
    ) == "clockTime";
    interval_ = byWallTime_
        ? magDEMInput::checkedScalar(dict, "progressInterval", 1e-3, 1e6, 10)
        : magDEMInput::checkedLabel(dict, "progressInterval", 1, 1000000000, 100);
    Info<< "Progress: a line every " << interval_
        << (byWallTime_ ? " s of wall time" : " coupling steps")
        << (dict.found("progressInterval") ? "" : " (the default)")
        << " (system/controlDict progressControl, progressInterval)" << endl;
}


Foam::scalar Foam::progressReport::wallSeconds() const
{
    return std::chrono::duration<scalar>(clock::now() - wallStart_).count();
}


Foam::scalar Foam::progressReport::rate(scalar wall) const
{
    return (time_.value() - startTime_)/max(wall, VSMALL);
}


void Foam::progressReport::start(const magDEMCloud& cloud)
{
    const magDEM::Simulation& sim = cloud.simulation();
    const magDEM::ForceAudit& audit = cloud.audit();
    const std::vector<magDEM::AuditRow> rows = dominantForces(audit);
    Info<< "Regime (force audit, d = " << audit.diameter << " m): ";
    if (rows.empty()) Info<< "no active force";
    for (std::size_t i = 0; i < std::min<std::size_t>(rows.size(), 3); ++i)
    {
        Info<< (i ? ", " : "largest at contact ") << rows[i].model.c_str() << ' '
            << rows[i].atContact << " N";
    }
    if (!rows.empty() && audit.dragAtLiquidSpeed > 0)
    {
        Info<< "; " << rows[0].model.c_str() << "/drag at the liquid speed "
            << audit.liquidSpeed << " m/s = " << rows[0].atContact/audit.dragAtLiquidSpeed;
    }
    Info<< nl;
    const scalar demStep = sim.timeStep();
    const std::string& integrator = sim.settings().integration.integrator;
    Info<< "DEM step " << demStep << " s (" << integrator.c_str()
        << (magDEM::isOverdamped(integrator) ? ", at the start: the motion sets it" : "")
        << "), " << time_.deltaTValue()/demStep << " DEM steps per coupling step of "
        << time_.deltaTValue() << " s, " << (time_.endTime().value() - time_.value())/demStep
        << " DEM steps to endTime " << time_.endTime().value() << " s" << nl
        << "Projected wall time: after the first coupling step (measured on it)" << endl;

    startTime_ = time_.value();
    startSteps_ = sim.stepCount();
    wallStart_ = clock::now();
}


void Foam::progressReport::printProjection(const magDEMCloud& cloud) const
{
    const scalar wall = wallSeconds();
    Info<< "Projected wall time to endTime " << time_.endTime().value() << " s: "
        << (time_.endTime().value() - startTime_)/rate(wall) << " s (measured on the first"
        << " coupling step: " << wall << " s for "
        << cloud.simulation().stepCount() - startSteps_ << " DEM steps)" << endl;
}


void Foam::progressReport::printProgress(const magDEMCloud& cloud, scalar wall) const
{
    const scalar t = time_.value();
    const scalar endTime = time_.endTime().value();
    const long steps = cloud.simulation().stepCount() - startSteps_;
    const scalar r = rate(wall);
    Info<< "Progress: t = " << t << " s of " << endTime << " s ("
        << 100*(t - startTime_)/max(endTime - startTime_, VSMALL) << " %), wall " << wall
        << " s, DEM steps " << steps << " (" << steps/max(wall, VSMALL)
        << " per wall s), rate " << r << " simulated s per wall s, ETA "
        << max(endTime - t, scalar(0))/max(r, VSMALL) << " s" << endl;
}


void Foam::progressReport::stepDone(const magDEMCloud& cloud)
{
    ++couplingSteps_;
    ++stepsSinceReport_;
    if (couplingSteps_ == 1)
    {
        printProjection(cloud);
    }
    const scalar wall = wallSeconds();
    const bool due = byWallTime_
        ? wall - lastReportWall_ >= interval_
        : stepsSinceReport_ >= interval_;
    if (due)
    {
        printProgress(cloud, wall);
        lastReportWall_ = wall;
        stepsSinceReport_ = 0;
    }
}
