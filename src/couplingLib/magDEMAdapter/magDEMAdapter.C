#include "magDEMAdapter.H"
#include "error.H"

#include "magDEM/scene/Simulation.hpp"

void Foam::magDEMAdapter::fail(const char* what, const std::exception& error)
{
    if (dynamic_cast<const magDEM::InstabilityError*>(&error))
    {
        FatalErrorInFunction
            << "magDEM became unstable while " << what << ":" << nl << error.what()
            << exit(FatalError);
    }
    FatalErrorInFunction
        << "magDEM error while " << what << ": " << error.what() << exit(FatalError);
    std::abort();  // not reached: exit(FatalError) does not return
}


void Foam::magDEMAdapter::fail
(
    const dictionary& dict,
    const char* what,
    const std::exception& error
)
{
    FatalIOErrorInFunction(dict)
        << "Cannot " << what << " of dictionary " << dict.name() << ": " << error.what()
        << exit(FatalIOError);
    std::abort();  // not reached
}
