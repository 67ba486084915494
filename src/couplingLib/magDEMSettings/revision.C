#include "revision.H"

#if __has_include("magFiltFoamRevision.H")
#include "magFiltFoamRevision.H"
#else
#define MAGFILTFOAM_REVISION "unknown"
#endif

Foam::word Foam::magFiltFoamRevision()
{
    return MAGFILTFOAM_REVISION;
}
