#include "fictitiousDomainMesh.H"
#include "coupled_solid_endpoint.hpp"

#include "emptyPolyPatch.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "Function1.H"
#include "Constant.H"

#include <memory>

#include "transfer_lib/io/mesh_readers.hpp"


::fsci::transfer::PolyhedralMesh Foam::fv::fictitiousDomainFluidCells
(
    const fvMesh& mesh,
    const word& optionName
)
{
    ::fsci::transfer::PolyhedralMesh cells;
    cells.name = mesh.time().path()/"constant"/"polyMesh";
    const pointField& points = mesh.points();
    const faceList& faces = mesh.faces();

    // One cell thick with empty front and back patches: each cell is the
    // polygon of its face with the smaller z, counter-clockwise in xy.
    labelList bottomFace(mesh.nCells(), -1);
    scalarList bottomZ(mesh.nCells(), GREAT);
    bool twoDimensional = false;
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        if (!isA<emptyPolyPatch>(patch) || patch.empty())
        {
            continue;
        }
        twoDimensional = true;
        const vectorField::subField areas = patch.faceAreas();
        const vectorField::subField centres = patch.faceCentres();
        forAll(patch, i)
        {
            if (mag(areas[i].z()) < (1 - 1e-8)*mag(areas[i]))
            {
                FatalErrorInFunction
                    << "fvOption " << optionName << ": face " << patch.start() + i
                    << " of the empty patch " << patch.name()
                    << " is not normal to z (normal " << areas[i]/mag(areas[i])
                    << "): a 2D mesh must be one cell thick in z"
                    << exit(FatalError);
            }
            const label celli = patch.faceCells()[i];
            if (centres[i].z() < bottomZ[celli])
            {
                bottomZ[celli] = centres[i].z();
                bottomFace[celli] = patch.start() + i;
            }
        }
    }

    if (twoDimensional)
    {
        cells.dim = 2;
        cells.points.reserve(2*points.size());
        for (const point& p : points)
        {
            cells.points.push_back(p.x());
            cells.points.push_back(p.y());
        }
        cells.cell_offsets.push_back(0);
        forAll(bottomFace, celli)
        {
            if (bottomFace[celli] < 0)
            {
                FatalErrorInFunction
                    << "fvOption " << optionName << ": cell " << celli
                    << " has no face on an empty patch: a 2D mesh must be "
                    << "one cell thick in z" << exit(FatalError);
            }
            const face& polygon = faces[bottomFace[celli]];
            scalar twiceArea = 0;
            forAll(polygon, i)
            {
                const point& a = points[polygon[i]];
                const point& b = points[polygon.nextLabel(i)];
                twiceArea += a.x()*b.y() - b.x()*a.y();
            }
            if (twiceArea > 0)
            {
                for (const label pointi : polygon)
                {
                    cells.cell_vertices.push_back(pointi);
                }
            }
            else
            {
                forAllReverse(polygon, i)
                {
                    cells.cell_vertices.push_back(polygon[i]);
                }
            }
            cells.cell_offsets.push_back(cells.cell_vertices.size());
        }
        return cells;
    }

    cells.dim = 3;
    cells.points.reserve(3*points.size());
    for (const point& p : points)
    {
        cells.points.push_back(p.x());
        cells.points.push_back(p.y());
        cells.points.push_back(p.z());
    }
    cells.face_offsets.push_back(0);
    for (const face& f : faces)
    {
        for (const label pointi : f)
        {
            cells.face_vertices.push_back(pointi);
        }
        cells.face_offsets.push_back(cells.face_vertices.size());
    }
    cells.cell_offsets.push_back(0);
    for (const cell& c : mesh.cells())
    {
        for (const label facei : c)
        {
            cells.cell_faces.push_back(facei);
        }
        cells.cell_offsets.push_back(cells.cell_faces.size());
    }
    return cells;
}


std::vector<double> Foam::fv::fictitiousDomainCellCentres(const fvMesh& mesh)
{
    std::vector<double> centres;
    centres.reserve(3*mesh.nCells());
    for (const point& centre : mesh.C().primitiveField())
    {
        centres.push_back(centre.x());
        centres.push_back(centre.y());
        centres.push_back(centre.z());
    }
    return centres;
}


Foam::scalar Foam::fv::fictitiousDomainTransportCoefficient
(
    const fvMesh& mesh,
    const word& optionName,
    const word& keyword,
    const char* meaning
)
{
    if (!mesh.foundObject<IOdictionary>("transportProperties"))
    {
        FatalErrorInFunction
            << "fvOption " << optionName << " needs the " << meaning << " "
            << keyword << " of constant/transportProperties for its penalty, "
            << "and the solver has not read that dictionary"
            << exit(FatalError);
    }
    const IOdictionary& transport =
        mesh.lookupObject<IOdictionary>("transportProperties");
    if
    (
        keyword == "DT" && !transport.found("DT")
     && transport.found("k") && transport.found("rho") && transport.found("Cp")
    )
    {
        const scalar k = dimensionedScalar
        (
            "k", dimPower/dimLength/dimTemperature, transport
        ).value();
        const scalar rhoCp = fictitiousDomainHeatCapacity(mesh);
        if (!(k > 0) || !(rhoCp > 0))
        {
            FatalIOErrorInFunction(transport)
                << "'k', 'rho' and 'Cp' must be positive for the penalty of "
                << "fvOption " << optionName << ", got k " << k
                << ", rho Cp " << rhoCp << exit(FatalIOError);
        }
        return k/rhoCp;
    }
    const scalar value =
        dimensionedScalar(keyword, dimViscosity, transport).value();
    if (!(value > 0))
    {
        FatalIOErrorInFunction(transport)
            << "'" << keyword << "' must be positive for the penalty of fvOption "
            << optionName << ", got " << value << exit(FatalIOError);
    }
    return value;
}


namespace
{
    // The body on the fluid cells of `mesh` at the current time.
    std::unique_ptr<fsci::fluid::FictitiousDomainBody> bodyOnFluidCells
    (
        const Foam::fvMesh& mesh,
        const fsci::transfer::FiniteElementMesh& body,
        fsci::fluid::RigidMotion motion,
        const Foam::word& optionName
    )
    {
        return std::make_unique<fsci::fluid::FictitiousDomainBody>
        (
            body,
            std::move(motion),
            Foam::fv::fictitiousDomainFluidCells(mesh, optionName),
            std::vector<double>(mesh.V().begin(), mesh.V().end()),
            Foam::fv::fictitiousDomainCellCentres(mesh),
            mesh.time().value(),
            1
        );
    }
}


std::unique_ptr<fsci::fluid::FictitiousDomainBody>
Foam::fv::fictitiousDomainBody
(
    const fvMesh& mesh,
    const dictionary& coeffs,
    const word& optionName,
    const fileName& bodyMeshFile,
    const label physicalGroup,
    ::fsci::fluid::RigidMotion motion
)
{
    try
    {
        const fsci::transfer::io::GmshMesh gmsh =
            physicalGroup < 0
          ? fsci::transfer::io::read_gmsh(bodyMeshFile)
          : fsci::transfer::io::read_gmsh(bodyMeshFile, int(physicalGroup));

        return bodyOnFluidCells(mesh, gmsh.mesh, std::move(motion), optionName);
    }
    catch (const fsci::transfer::InputError& error)
    {
        FatalIOErrorInFunction(coeffs)
            << "fvOption " << optionName << ", bodyMesh " << bodyMeshFile
            << ": " << error.what() << exit(FatalIOError);
    }
    return nullptr;
}


bool Foam::fv::fictitiousDomainIsCoupled
(
    const dictionary& coeffs,
    const word& optionName
)
{
    if (!coeffs.lookupOrDefault<bool>("coupledSolid", false))
    {
        return false;
    }
    if (!fsci::fluid::CoupledSolidEndpoint::active())
    {
        FatalIOErrorInFunction(coeffs)
            << "fvOption " << optionName << ": coupledSolid needs"
            << " fictitiousDomainFoam with system/couplingProperties (the"
            << " coupled solid's channel)" << exit(FatalIOError);
    }
    for (const word keyword : {"bodyMesh", "motion", "physicalGroup"})
    {
        if (coeffs.found(keyword))
        {
            FatalIOErrorInFunction(coeffs)
                << "fvOption " << optionName << ": '" << keyword
                << "' does not go with coupledSolid (the solid's mesh and"
                << " motion come from the coupler)" << exit(FatalIOError);
        }
    }
    return true;
}


std::unique_ptr<fsci::fluid::FictitiousDomainBody>
Foam::fv::fictitiousDomainCoupledBody
(
    const fvMesh& mesh,
    const dictionary& coeffs,
    const word& optionName
)
{
    try
    {
        return bodyOnFluidCells
        (
            mesh,
            fsci::fluid::CoupledSolidEndpoint::active()->solid_mesh(),
            fsci::fluid::RigidMotion(),
            optionName
        );
    }
    catch (const fsci::transfer::InputError& error)
    {
        FatalIOErrorInFunction(coeffs)
            << "fvOption " << optionName << ", coupled solid: "
            << error.what() << exit(FatalIOError);
    }
    return nullptr;
}


namespace
{
    // A Function1<vector> of time as the plain class's function; a constant
    // zero is no function (no motion).
    fsci::fluid::VectorFunction timeFunction
    (
        const Foam::dictionary& motion,
        const Foam::word& keyword
    )
    {
        if (!motion.found(keyword))
        {
            return {};
        }
        std::shared_ptr<Foam::Function1<Foam::vector>> function
        (
            Foam::Function1<Foam::vector>::New(keyword, motion).ptr()
        );
        if
        (
            Foam::isA<Foam::Function1Types::Constant<Foam::vector>>(*function)
         && Foam::mag(function->value(0)) == 0
        )
        {
            return {};
        }
        return [function](const double t)
        {
            const Foam::vector value = function->value(t);
            return fsci::fluid::Vector{value.x(), value.y(), value.z()};
        };
    }
}


fsci::fluid::RigidMotion Foam::fv::fictitiousDomainMotion
(
    const dictionary& coeffs,
    const word& optionName
)
{
    fsci::fluid::RigidMotion result;
    if (!coeffs.found("motion"))
    {
        return result;
    }
    const dictionary& motion = coeffs.subDict("motion");
    result.velocity = timeFunction(motion, "velocity");
    result.angular_velocity = timeFunction(motion, "angularVelocity");
    const vector centre =
        motion.lookupOrDefault<vector>("rotationCentre", Zero);
    result.rotation_centre = {centre.x(), centre.y(), centre.z()};
    return result;
}


Foam::fv::fictitiousDomainOverlapCheck::fictitiousDomainOverlapCheck
(
    const ::fsci::fluid::FictitiousDomainBody& body,
    const word& optionName,
    const fileName& bodyMeshFile,
    const scalar time
)
:
    optionName_(optionName),
    bodyMeshFile_(bodyMeshFile),
    initialOverlap_(returnReduce(body.overlap_measure(), sumOp<scalar>())),
    initialMeasure_(body.body_measure()),
    fullyInside_(initialOverlap_ >= (1 - 1e-9)*initialMeasure_)
{
    if (!(initialOverlap_ > 0))
    {
        FatalErrorInFunction
            << "fvOption " << optionName_ << ": the body " << bodyMeshFile_
            << " lies entirely outside the fluid domain at t = " << time
            << exit(FatalError);
    }
}


void Foam::fv::fictitiousDomainOverlapCheck::check
(
    const ::fsci::fluid::FictitiousDomainBody& body,
    const scalar time
) const
{
    const scalar overlap =
        returnReduce(body.overlap_measure(), sumOp<scalar>());
    // As fractions of the body's measure, which a deforming body changes.
    const scalar coveredFraction = overlap/body.body_measure();
    if
    (
        fullyInside_
      ? coveredFraction < (1 - 1e-9)*initialOverlap_/initialMeasure_
      : !(overlap > 0)
    )
    {
        FatalErrorInFunction
            << "fvOption " << optionName_ << ": the body " << bodyMeshFile_
            << " leaves the fluid domain at t = " << time << " (overlap "
            << overlap << " of " << initialOverlap_ << " at the start, "
            << (fullyInside_ ? "fully" : "partly") << " inside then)"
            << exit(FatalError);
    }
}


void Foam::fv::fictitiousDomainMove
(
    ::fsci::fluid::FictitiousDomainBody& body,
    const word& optionName,
    const scalar time
)
{
    try
    {
        body.move_to(time);
    }
    catch (const fsci::transfer::InputError& error)
    {
        FatalErrorInFunction
            << "fvOption " << optionName << ": " << error.what()
            << exit(FatalError);
    }
}


void Foam::fv::fictitiousDomainSetNodalState
(
    ::fsci::fluid::FictitiousDomainBody& body,
    const fictitiousDomainOverlapCheck& overlapCheck,
    const word& optionName,
    const scalar time,
    const std::vector<double>& positions,
    const std::vector<double>& velocities
)
{
    try
    {
        body.set_nodal_state(positions, velocities);
    }
    catch (const fsci::transfer::InputError& error)
    {
        FatalErrorInFunction
            << "fvOption " << optionName << ", coupled solid at t = " << time
            << ": " << error.what() << exit(FatalError);
    }
    overlapCheck.check(body, time);
}


Foam::scalar Foam::fv::fictitiousDomainHeatCapacity(const fvMesh& mesh)
{
    if (!mesh.foundObject<IOdictionary>("transportProperties"))
    {
        return 1;
    }
    const IOdictionary& transport =
        mesh.lookupObject<IOdictionary>("transportProperties");
    if (transport.found("rho") && transport.found("Cp"))
    {
        return
            dimensionedScalar("rho", dimDensity, transport).value()
           *dimensionedScalar
            (
                "Cp", dimEnergy/dimMass/dimTemperature, transport
            ).value();
    }
    return 1;
}


Foam::fileName Foam::fv::fictitiousDomainBodyMeshFile
(
    const fvMesh& mesh,
    const dictionary& coeffs
)
{
    fileName bodyMeshFile = coeffs.get<fileName>("bodyMesh");
    bodyMeshFile.expand();
    if (!bodyMeshFile.isAbsolute())
    {
        bodyMeshFile = mesh.time().globalPath()/bodyMeshFile;
    }
    return bodyMeshFile;
}


Foam::scalar Foam::fv::fictitiousDomainPositiveEntry
(
    const dictionary& coeffs,
    const word& optionName,
    const word& keyword,
    const scalar defaultValue
)
{
    const scalar value = coeffs.lookupOrDefault<scalar>(keyword, defaultValue);
    if (!(value > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "'" << keyword << "' of fvOption " << optionName
            << " must be positive, got " << value << exit(FatalIOError);
    }
    return value;
}


Foam::autoPtr<Foam::OFstream> Foam::fv::fictitiousDomainOutputFile
(
    const Time& time,
    const word& optionName,
    const word& file,
    const std::string& header
)
{
    autoPtr<OFstream> stream;
    if (Pstream::master())
    {
        const fileName directory =
            time.globalPath()/"postProcessing"/optionName/time.timeName();
        mkDir(directory);
        stream.reset(new OFstream(directory/file));
        stream().precision(16);
        stream() << header.c_str() << nl;
    }
    return stream;
}


void Foam::fv::fictitiousDomainCopyCoveredFraction
(
    const ::fsci::fluid::FictitiousDomainBody& body,
    volScalarField& chi
)
{
    const std::vector<double>& fraction = body.covered_fraction();
    forAll(chi, celli)
    {
        chi[celli] = fraction[celli];
    }
    chi.correctBoundaryConditions();
}
