#include "fictitiousDomainTemperatureSource.H"
#include "fictitiousDomainMesh.H"

#include "addToRunTimeSelectionTable.H"
#include "fvMatrices.H"
#include "fvmSup.H"

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(fictitiousDomainTemperatureSource, 0);
    addToRunTimeSelectionTable
    (
        option,
        fictitiousDomainTemperatureSource,
        dictionary
    );
}
}


Foam::fv::fictitiousDomainTemperatureSource::fictitiousDomainTemperatureSource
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
    bodyTemperature_(0),
    penaltyFactor_(1e6),
    diffusivity_(0),
    body_(),
    chi_
    (
        IOobject
        (
            sourceName + ":chi",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero)
    )
{
    read(dict);

    diffusivity_ = fictitiousDomainTransportCoefficient
    (
        mesh_, name_, "DT", "thermal diffusivity"
    );
    // A fixed body: only chi is used, computed once.
    body_ = fictitiousDomainBody
    (
        mesh_, coeffs_, name_, bodyMeshFile_, physicalGroup_,
        fsci::fluid::RigidMotion()
    );
    if (!(returnReduce(body_->overlap_measure(), sumOp<scalar>()) > 0))
    {
        FatalErrorInFunction
            << "fvOption " << name_ << ": the body " << bodyMeshFile_
            << " lies entirely outside the fluid domain" << exit(FatalError);
    }

    const std::vector<double>& chi = body_->covered_fraction();
    forAll(chi_, celli)
    {
        chi_[celli] = chi[celli];
    }
    chi_.correctBoundaryConditions();

    Info<< incrIndent << indent << "- body " << bodyMeshFile_
        << ": covered volume " << gSum(chi_.primitiveField()*mesh_.V().field())
        << ", temperature " << bodyTemperature_
        << ", penalty factor " << penaltyFactor_ << decrIndent << endl;
}


void Foam::fv::fictitiousDomainTemperatureSource::addSup
(
    fvMatrix<scalar>& eqn,
    const label fieldi
)
{
    const volScalarField& T = eqn.psi();
    const std::vector<double> penalty =
        body_->penalty(penaltyFactor_, mesh_.time().deltaTValue(), diffusivity_);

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
    forAll(implicitCoefficient, celli)
    {
        implicitCoefficient[celli] = penalty[celli]*chi_[celli];
    }
    const dimensionedScalar bodyTemperature
    (
        "bodyTemperature",
        T.dimensions(),
        bodyTemperature_
    );

    // S = r chi T_s - r chi T on the right-hand side.
    eqn += implicitCoefficient*bodyTemperature;
    eqn -= fvm::Sp(implicitCoefficient, T);
}


bool Foam::fv::fictitiousDomainTemperatureSource::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }

    fieldNames_ = coeffs_.lookupOrDefault<wordList>("fields", wordList(1, "T"));
    applied_.setSize(fieldNames_.size(), false);

    // get<> fails with the dictionary's file and the missing key named.
    bodyMeshFile_ = coeffs_.get<fileName>("bodyMesh");
    bodyMeshFile_.expand();
    if (!bodyMeshFile_.isAbsolute())
    {
        bodyMeshFile_ = mesh_.time().globalPath()/bodyMeshFile_;
    }
    physicalGroup_ = coeffs_.lookupOrDefault<label>("physicalGroup", -1);
    bodyTemperature_ = coeffs_.get<scalar>("temperature");

    penaltyFactor_ = coeffs_.lookupOrDefault<scalar>("penaltyFactor", 1e6);
    if (!(penaltyFactor_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "'penaltyFactor' of fvOption " << name_
            << " must be positive, got " << penaltyFactor_
            << exit(FatalIOError);
    }

    return true;
}
