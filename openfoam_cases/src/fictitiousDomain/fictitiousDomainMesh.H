/*---------------------------------------------------------------------------*\
    fsci: the fluid mesh as transfer_lib sees it, shared by the
    fictitious-domain fvOptions (momentum and temperature) so that both hand
    FictitiousDomainBody the same cells.
\*---------------------------------------------------------------------------*/

#ifndef fictitiousDomainMesh_H
#define fictitiousDomainMesh_H

#include "fvMesh.H"

#include "transfer_lib/mesh/mesh.hpp"

#include <vector>

namespace Foam
{
namespace fv
{

// The fluid cells as transfer_lib polygons (2D: one cell thick with empty
// patches normal to z) or polyhedra (3D). A mesh that is neither is a fatal
// error naming the fvOption `optionName` and the offending face or cell.
::fsci::transfer::PolyhedralMesh fictitiousDomainFluidCells
(
    const fvMesh& mesh,
    const word& optionName
);

// The solver's cell centres, 3 coordinates per cell.
std::vector<double> fictitiousDomainCellCentres(const fvMesh& mesh);

} // End namespace fv
} // End namespace Foam

#endif
