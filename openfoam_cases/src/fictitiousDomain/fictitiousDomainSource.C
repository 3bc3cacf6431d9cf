#include "fictitiousDomainSource.H"
#include "fictitiousDomainMesh.H"

#include "addToRunTimeSelectionTable.H"
#include "fvMatrices.H"
#include "fvmSup.H"

#include <utility>

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(fictitiousDomainSource, 0);
    addToRunTimeSelectionTable(option, fictitiousDomainSource, dictionary);
}
}


namespace
{
    fsci::fluid::Vector toArray(const Foam::vector& value)
    {
        return {value.x(), value.y(), value.z()};
    }

    // The covered fraction and the force density are written with the
    // solver's fields.
    Foam::IOobject writtenField(const Foam::word& name, const Foam::fvMesh& mesh)
    {
        return Foam::IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            Foam::IOobject::NO_READ,
            Foam::IOobject::AUTO_WRITE
        );
    }
}


Foam::fv::fictitiousDomainSource::fictitiousDomainSource
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(sourceName, modelType, dict, mesh),
    bodyMeshFile_(),
    physicalGroup_(-1),
    penaltyFactor_(1),
    rho_(1),
    motion_(),
    viscosity_(0),
    body_(),
    chi_
    (
        writtenField(sourceName + ":chi", mesh),
        mesh,
        dimensionedScalar(dimless, Zero)
    ),
    forceDensity_
    (
        writtenField(sourceName + ":forceDensity", mesh),
        mesh,
        dimensionedVector(dimAcceleration, Zero)
    ),
    lastTimeIndex_(-1),
    forceFile_()
{
    read(dict);

    viscosity_ = fictitiousDomainTransportCoefficient
    (
        mesh_, name_, "nu", "kinematic viscosity"
    );
    body_ = fictitiousDomainBody
    (
        mesh_, coeffs_, name_, bodyMeshFile_, physicalGroup_, motion_
    );

    const Time& time = mesh_.time();
    checkOverlap("at t = " + Foam::name(time.value()));
    copyCellData();

    if (Pstream::master())
    {
        const fileName directory =
            time.globalPath()/"postProcessing"/name_/time.timeName();
        mkDir(directory);
        forceFile_.reset(new OFstream(directory/"force.csv"));
        forceFile_().precision(12);
        forceFile_()
            << "time,force_x,force_y,force_z,torque_x,torque_y,torque_z,"
            << "max_constraint_violation" << nl;
    }

    Info<< incrIndent << indent << "- body " << bodyMeshFile_
        << ": covered volume " << gSum(chi_.primitiveField()*mesh_.V().field())
        << ", penalty factor " << penaltyFactor_
        << (motion_.is_fixed() ? ", fixed" : ", moving") << decrIndent << endl;
}


void Foam::fv::fictitiousDomainSource::checkOverlap(const word& when) const
{
    if (!(returnReduce(body_->overlap_measure(), sumOp<scalar>()) > 0))
    {
        FatalErrorInFunction
            << "fvOption " << name_ << ": the body " << bodyMeshFile_
            << " lies entirely outside the fluid domain " << when
            << exit(FatalError);
    }
}


void Foam::fv::fictitiousDomainSource::copyCellData()
{
    const std::vector<double>& chi = body_->covered_fraction();
    const std::vector<double> forceDensity = body_->force_density();
    forAll(chi_, celli)
    {
        chi_[celli] = chi[celli];
        forceDensity_[celli] = vector
        (
            forceDensity[3*celli],
            forceDensity[3*celli + 1],
            forceDensity[3*celli + 2]
        );
    }
    chi_.correctBoundaryConditions();
    forceDensity_.correctBoundaryConditions();
}


void Foam::fv::fictitiousDomainSource::updateMultiplier
(
    const volVectorField& U
)
{
    const Time& time = mesh_.time();
    const bool firstCall = lastTimeIndex_ < 0;
    const bool newTimeStep = time.timeIndex() != lastTimeIndex_;
    lastTimeIndex_ = time.timeIndex();

    // vector is three contiguous scalars.
    const double* velocity =
        reinterpret_cast<const double*>(U.primitiveField().cdata());
    const std::vector<double> penalty =
        body_->penalty(penaltyFactor_, time.deltaTValue(), viscosity_);
    const scalar violation = returnReduce
    (
        body_->update_multiplier(velocity, penalty),
        maxOp<scalar>()
    );

    // On the first outer iteration of a time step, U is the last step's
    // solution and the updated multiplier its whole constraint force. The
    // body has not moved yet: the torque is about its centre at that time.
    if (newTimeStep && !firstCall)
    {
        const fsci::fluid::Vector force = body_->total_force();
        const fsci::fluid::Vector torque = body_->total_torque();
        const vector totalForce =
            rho_*returnReduce(vector(force[0], force[1], force[2]), sumOp<vector>());
        const vector totalTorque =
            rho_*returnReduce(vector(torque[0], torque[1], torque[2]), sumOp<vector>());
        if (forceFile_.valid())
        {
            forceFile_()
                << time.value() - time.deltaTValue() << ','
                << totalForce.x() << ',' << totalForce.y() << ','
                << totalForce.z() << ',' << totalTorque.x() << ','
                << totalTorque.y() << ',' << totalTorque.z() << ','
                << violation << endl;
        }
    }

    if (newTimeStep && !motion_.is_fixed())
    {
        body_->move_to(time.value());
        checkOverlap("at t = " + Foam::name(time.value()));
    }
    copyCellData();
}


void Foam::fv::fictitiousDomainSource::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    const volVectorField& U = eqn.psi();
    updateMultiplier(U);

    const std::vector<double> penalty =
        body_->penalty(penaltyFactor_, mesh_.time().deltaTValue(), viscosity_);
    const std::vector<double>& chi = body_->covered_fraction();
    const std::vector<double>& solidVelocity = body_->solid_velocity();
    const std::vector<double>& multiplier = body_->multiplier();

    volScalarField::Internal implicitCoefficient
    (
        IOobject
        (
            name_ + ":implicitCoefficient",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedScalar(dimless/dimTime, Zero)
    );
    volVectorField::Internal explicitPart
    (
        IOobject
        (
            name_ + ":explicitPart",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedVector(dimAcceleration, Zero)
    );
    forAll(implicitCoefficient, celli)
    {
        implicitCoefficient[celli] = penalty[celli]*chi[celli];
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            explicitPart[celli][d] =
                penalty[celli]*chi[celli]*solidVelocity[3*celli + d]
              - chi[celli]*multiplier[3*celli + d];
        }
    }

    // S = (r chi u_s - chi lambda) - r chi U on the right-hand side.
    eqn += explicitPart;
    eqn -= fvm::Sp(implicitCoefficient, U);
}


bool Foam::fv::fictitiousDomainSource::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }

    fieldNames_ = coeffs_.lookupOrDefault<wordList>("fields", wordList(1, "U"));
    applied_.setSize(fieldNames_.size(), false);

    // get<> fails with the dictionary's file and the missing key named.
    bodyMeshFile_ = coeffs_.get<fileName>("bodyMesh");
    bodyMeshFile_.expand();
    if (!bodyMeshFile_.isAbsolute())
    {
        bodyMeshFile_ = mesh_.time().globalPath()/bodyMeshFile_;
    }
    physicalGroup_ = coeffs_.lookupOrDefault<label>("physicalGroup", -1);

    penaltyFactor_ = coeffs_.lookupOrDefault<scalar>("penaltyFactor", 1);
    if (!(penaltyFactor_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "'penaltyFactor' of fvOption " << name_
            << " must be positive, got " << penaltyFactor_
            << exit(FatalIOError);
    }
    rho_ = coeffs_.lookupOrDefault<scalar>("rho", 1);
    if (!(rho_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "'rho' of fvOption " << name_ << " must be positive, got "
            << rho_ << exit(FatalIOError);
    }

    motion_ = fsci::fluid::RigidMotion();
    if (coeffs_.found("motion"))
    {
        const dictionary& motion = coeffs_.subDict("motion");
        motion_.velocity =
            toArray(motion.lookupOrDefault<vector>("velocity", Zero));
        motion_.rotation_centre =
            toArray(motion.lookupOrDefault<vector>("rotationCentre", Zero));
        motion_.angular_velocity =
            toArray(motion.lookupOrDefault<vector>("angularVelocity", Zero));
    }

    return true;
}
