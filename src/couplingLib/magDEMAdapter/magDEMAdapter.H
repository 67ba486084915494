/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Namespace
    Foam::magDEMAdapter

Description
    The seam between OpenFOAM and magDEM, the one place where
    - magDEM's exceptions (std::invalid_argument for bad settings or input
      files, magDEM::InstabilityError for an unstable trajectory, any other
      std::exception) become OpenFOAM fatal errors: every call into magDEM
      from couplingLib, the solver and the utilities runs through guarded(),
      so that no exception reaches std::terminate;
    - Foam::vector and magDEM::Vec3 (Eigen) are converted.

Usage
    \verbatim
    magDEMAdapter::guarded("advancing the particles", [&] { sim.advance(dt); });
    const auto p = magDEMAdapter::guarded(dict, "reading the particles", [&]
    {
        return magDEM::readPositions(file, density);
    });
    \endverbatim

SourceFiles
    magDEMAdapter.C

\*---------------------------------------------------------------------------*/

#ifndef magDEMAdapter_H
#define magDEMAdapter_H

#include "vector.H"
#include "dictionary.H"
#include "error.H"

#include "magDEM/core/Types.hpp"

#include <exception>

namespace Foam
{
namespace magDEMAdapter
{

inline magDEM::Vec3 toVec3(const vector& v)
{
    return magDEM::Vec3(v.x(), v.y(), v.z());
}

inline vector toVector(const magDEM::Vec3& v)
{
    return vector(v.x(), v.y(), v.z());
}

//- FatalError of the exception caught while doing 'what'
[[noreturn]] void fail(const char* what, const std::exception& error);

//- FatalIOError of dict for the exception caught while doing 'what'
[[noreturn]] void fail(const dictionary& dict, const char* what, const std::exception& error);

//- call(), its exceptions as FatalError naming 'what'
template<class Call>
auto guarded(const char* what, Call&& call) -> decltype(call())
{
    try
    {
        return call();
    }
    catch (const Foam::error&)
    {
        throw;  // OpenFOAM's own (an IO error thrown to a function object)
    }
    catch (const std::exception& error)
    {
        fail(what, error);
    }
}

//- call(), its exceptions as FatalIOError of dict (the input it reads)
template<class Call>
auto guarded(const dictionary& dict, const char* what, Call&& call) -> decltype(call())
{
    try
    {
        return call();
    }
    catch (const Foam::error&)
    {
        throw;
    }
    catch (const std::exception& error)
    {
        fail(dict, what, error);
    }
}

} // End namespace magDEMAdapter
} // End namespace Foam

#endif
