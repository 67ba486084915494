/*---------------------------------------------------------------------------*\
Description
    The revision of the source the library was built from: git describe
    --always --dirty at build time (./Allwmake writes it into the build
    tree), "unknown" without git.

SourceFiles
    revision.C

\*---------------------------------------------------------------------------*/

#ifndef magFiltFoamRevision_H_
#define magFiltFoamRevision_H_

#include "word.H"

namespace Foam
{

//- The revision of the source, e.g. cafa121 or cafa121-dirty
word magFiltFoamRevision();

} // End namespace Foam

#endif
