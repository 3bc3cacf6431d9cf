/*---------------------------------------------------------------------------*\
    fsci: what the fictitious-domain fvOptions (momentum and temperature)
    share: the fluid mesh as transfer_lib sees it, the body read onto it, and
    the transport coefficient that scales the penalty, so that both hand
    FictitiousDomainBody the same cells and check their input the same way.
\*---------------------------------------------------------------------------*/

#ifndef fictitiousDomainMesh_H
#define fictitiousDomainMesh_H

#include "fvMesh.H"

#include "fictitious_domain_body.hpp"

#include "transfer_lib/mesh/mesh.hpp"

#include <memory>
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

// The positive coefficient `keyword` of constant/transportProperties (nu for
// the momentum penalty, DT for the temperature penalty, both m^2/s). A solver
// that has not read the dictionary, or a value <= 0, is fatal, naming the
// fvOption, the keyword and what it is (`meaning`).
scalar fictitiousDomainTransportCoefficient
(
    const fvMesh& mesh,
    const word& optionName,
    const word& keyword,
    const char* meaning
);

// The body meshed in `bodyMeshFile` (only its physical group
// `physicalGroup` when that is >= 0), on the fluid cells of `mesh` at the
// current time, with the given motion. The projection runs on one thread:
// the solver's MPI ranks already use the cores. Bad input is a fatal IO
// error on the option's coefficients `coeffs`, naming the file.
std::unique_ptr<::fsci::fluid::FictitiousDomainBody> fictitiousDomainBody
(
    const fvMesh& mesh,
    const dictionary& coeffs,
    const word& optionName,
    const fileName& bodyMeshFile,
    const label physicalGroup,
    const ::fsci::fluid::RigidMotion& motion
);

} // End namespace fv
} // End namespace Foam

#endif
