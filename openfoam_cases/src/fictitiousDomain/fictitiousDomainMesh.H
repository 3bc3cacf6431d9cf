/*---------------------------------------------------------------------------*\
    fsci: what the fictitious-domain fvOptions (momentum and temperature)
    share: the fluid mesh as transfer_lib sees it, the body read onto it,
    its motion (Function1s of time) read from the `motion` block, the rule
    for a body leaving the domain, and the transport coefficient that scales
    the penalty, their common dictionary entries, covered-fraction field,
    source-term fields and postProcessing CSV file, so that both hand
    FictitiousDomainBody the same cells and check their input the same way.
\*---------------------------------------------------------------------------*/

#ifndef fictitiousDomainMesh_H
#define fictitiousDomainMesh_H

#include "fvMesh.H"
#include "volFields.H"
#include "OFstream.H"
#include "autoPtr.H"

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
// fvOption, the keyword and what it is (`meaning`). For "DT" a dictionary
// without DT but with k, rho and Cp gives k/(rho Cp) (fictitiousDomainFoam's
// heat in rho c / k form).
scalar fictitiousDomainTransportCoefficient
(
    const fvMesh& mesh,
    const word& optionName,
    const word& keyword,
    const char* meaning
);

// The `motion` sub-dictionary of `coeffs` (none: a fixed body):
//     velocity         Function1<vector> of time, m/s     (optional)
//     angularVelocity  Function1<vector> of time, rad/s   (optional)
//     rotationCentre   vector at t = 0                    (optional, 0)
// e.g. `velocity (1 0 0);` or `velocity { type sine; ... }`. A constant zero
// is no motion. The returned functions share ownership of the Function1s.
::fsci::fluid::RigidMotion fictitiousDomainMotion
(
    const dictionary& coeffs,
    const word& optionName
);

// The rule for a body leaving the fluid domain. At the start the body's
// overlap with the fluid mesh (summed over the ranks) must be positive. A
// body fully inside then (overlap >= (1 - 1e-9) of its measure) has left
// when the overlap drops below (1 - 1e-9) of the initial one; a body only
// partly inside (a wall slab longer than the channel) has left when the
// overlap is zero. Overlaps are taken as fractions of the body's measure,
// which a deforming (coupled) body changes. Both are fatal errors naming the
// option, the file and t.
class fictitiousDomainOverlapCheck
{
    word optionName_;
    fileName bodyMeshFile_;
    scalar initialOverlap_;
    scalar initialMeasure_;
    bool fullyInside_;

public:

    fictitiousDomainOverlapCheck
    (
        const ::fsci::fluid::FictitiousDomainBody& body,
        const word& optionName,
        const fileName& bodyMeshFile,
        const scalar time
    );

    // After each move.
    void check(const ::fsci::fluid::FictitiousDomainBody& body, scalar time)
        const;
};

// Moves the body to `time`: a transfer_lib InputError (a motion that leaves
// the plane in 2D or turns its axis) is a fatal error naming the option.
void fictitiousDomainMove
(
    ::fsci::fluid::FictitiousDomainBody& body,
    const word& optionName,
    scalar time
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
    ::fsci::fluid::RigidMotion motion
);

// `coupledSolid yes;` in `coeffs`: the body is the coupled solid of
// fictitiousDomainFoam's coupler (coupled_solid_endpoint.hpp), not a mesh file,
// and it has no `motion` (the solid moves it). A coupled option in a solver
// without a coupling (no system/couplingProperties), or with a `bodyMesh` or a
// `motion`, is a fatal IO error naming the option.
bool fictitiousDomainIsCoupled
(
    const dictionary& coeffs,
    const word& optionName
);

// The coupled solid's reference mesh on the fluid cells of `mesh`, and the
// endpoint it is attached to (the caller attaches its hooks).
std::unique_ptr<::fsci::fluid::FictitiousDomainBody> fictitiousDomainCoupledBody
(
    const fvMesh& mesh,
    const dictionary& coeffs,
    const word& optionName
);

// The coupled solid's nodal state (a state message of the coupler) into the
// body, then the leaving-the-domain check; arrays of the wrong size are a
// fatal error naming the option and the time.
void fictitiousDomainSetNodalState
(
    ::fsci::fluid::FictitiousDomainBody& body,
    const fictitiousDomainOverlapCheck& overlapCheck,
    const word& optionName,
    const scalar time,
    const std::vector<double>& positions,
    const std::vector<double>& velocities
);

// rho*Cp of constant/transportProperties when both are there (the heat of
// the penalty in watts), else 1 (kinematic heat, K m^3/s).
scalar fictitiousDomainHeatCapacity(const fvMesh& mesh);

// The `bodyMesh` entry of `coeffs` (required; get<> fails naming the
// dictionary's file and the key), environment variables expanded, relative to
// the case directory.
fileName fictitiousDomainBodyMeshFile
(
    const fvMesh& mesh,
    const dictionary& coeffs
);

// The entry `keyword` of `coeffs` (default `defaultValue`); a value <= 0 is a
// fatal IO error naming the keyword and the fvOption.
scalar fictitiousDomainPositiveEntry
(
    const dictionary& coeffs,
    const word& optionName,
    const word& keyword,
    const scalar defaultValue
);

// On the master: postProcessing/<optionName>/<start time>/<file> with its
// `header` line, 16 digits; elsewhere empty (the rows are reduced first).
autoPtr<OFstream> fictitiousDomainOutputFile
(
    const Time& time,
    const word& optionName,
    const word& file,
    const std::string& header
);

// Copies the body's covered fraction into `chi` (the written field).
void fictitiousDomainCopyCoveredFraction
(
    const ::fsci::fluid::FictitiousDomainBody& body,
    volScalarField& chi
);

// A cell field of the source term, neither read nor written nor registered.
template<class Type>
DimensionedField<Type, volMesh> fictitiousDomainSourceField
(
    const fvMesh& mesh,
    const word& name,
    const dimensioned<Type>& value
)
{
    return DimensionedField<Type, volMesh>
    (
        IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        value
    );
}

} // End namespace fv
} // End namespace Foam

#endif
