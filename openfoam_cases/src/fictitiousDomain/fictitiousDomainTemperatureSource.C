#include "fictitiousDomainTemperatureSource.H"
#include "coupled_solid_endpoint.hpp"

#include "addToRunTimeSelectionTable.H"
#include "fvMatrices.H"
#include "fvmSup.H"

#include <utility>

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
    coupled_(false),
    bodyMeshFile_(),
    physicalGroup_(-1),
    bodyTemperature_(),
    penaltyFactor_(1e6),
    diffusivity_(0),
    heatCapacity_(1),
    body_(),
    overlapCheck_(),
    nodalTemperatureGiven_(false),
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
    ),
    lastTimeIndex_(-1),
    lastPenalty_(),
    lastTime_(0),
    pendingHeatFlow_(0),
    pendingTimeIndex_(-1),
    writtenTimeIndex_(-1),
    heatFlowFile_()
{
    read(dict);

    diffusivity_ = fictitiousDomainTransportCoefficient
    (
        mesh_, name_, "DT", "thermal diffusivity"
    );
    heatCapacity_ = fictitiousDomainHeatCapacity(mesh_);
    body_ = coupled_
      ? fictitiousDomainCoupledBody(mesh_, coeffs_, name_)
      : fictitiousDomainBody
        (
            mesh_, coeffs_, name_, bodyMeshFile_, physicalGroup_,
            fictitiousDomainMotion(coeffs_, name_)
        );
    const Time& time = mesh_.time();
    overlapCheck_.reset
    (
        new fictitiousDomainOverlapCheck
        (
            *body_, name_, bodyMeshFile_, time.value()
        )
    );
    if (coupled_)
    {
        // The solid's temperatures come with its first state.
        nodalTemperatureGiven_ = true;
        attachToCoupler();
    }
    else
    {
        body_->set_uniform_temperature(bodyTemperature_->value(time.value()));
    }

    fictitiousDomainCopyCoveredFraction(*body_, chi_);
    heatFlowFile_ = fictitiousDomainOutputFile
    (
        time, name_, "heatFlow.csv", "time,heat_flow"
    );

    Info<< incrIndent << indent << "- body " << bodyMeshFile_
        << ": covered volume " << gSum(chi_.primitiveField()*mesh_.V().field())
        << ", temperature ";
    if (coupled_)
    {
        Info<< "of the coupled solid";
    }
    else
    {
        Info<< bodyTemperature_->value(time.value());
    }
    Info<< ", penalty factor " << penaltyFactor_
        << (coupled_ ? ", coupled" : body_->is_fixed() ? ", fixed" : ", moving")
        << decrIndent << endl;
}


void Foam::fv::fictitiousDomainTemperatureSource::attachToCoupler()
{
    fsci::fluid::CoupledBodyHooks hooks;
    hooks.apply_state =
        [this]
        (
            const std::vector<double>& positions,
            const std::vector<double>& velocities,
            const std::vector<double>& temperatures
        )
        {
            fictitiousDomainSetNodalState
            (
                *body_, *overlapCheck_, name_, mesh_.time().value(),
                positions, velocities
            );
            setNodalTemperature(temperatures);
            fictitiousDomainCopyCoveredFraction(*body_, chi_);
        };
    hooks.add_reaction =
        [this](fsci::fluid::CoupledReactionContribution& share)
        {
            const volScalarField& T =
                mesh_.lookupObject<volScalarField>(fieldNames_[0]);
            const std::vector<double> heat = body_->nodal_heat
            (
                T.primitiveField().cdata(),
                body_->penalty
                (
                    penaltyFactor_, mesh_.time().deltaTValue(), diffusivity_
                )
            );
            for (std::size_t i = 0; i < share.heat.size(); ++i)
            {
                share.heat[i] += heatCapacity_*heat[i];
            }
        };
    fsci::fluid::CoupledSolidEndpoint::active()->attach(std::move(hooks));
}


void Foam::fv::fictitiousDomainTemperatureSource::setNodalTemperature
(
    std::vector<double> temperature
)
{
    try
    {
        body_->set_nodal_temperature(std::move(temperature));
    }
    catch (const fsci::transfer::InputError& error)
    {
        FatalErrorInFunction
            << "fvOption " << name_ << ": " << error.what()
            << exit(FatalError);
    }
    nodalTemperatureGiven_ = true;
}


Foam::fv::fictitiousDomainTemperatureSource::
~fictitiousDomainTemperatureSource()
{
    // The run ended (normally: a fatal error or an unstable exit leaves
    // without destructors) after the step of the pending heat flow.
    writeRow(pendingTimeIndex_, lastTime_, pendingHeatFlow_);
}


Foam::scalar Foam::fv::fictitiousDomainTemperatureSource::heatFlow
(
    const volScalarField& T
) const
{
    return heatCapacity_*returnReduce
    (
        body_->penalty_heat_flow(T.primitiveField().cdata(), lastPenalty_),
        sumOp<scalar>()
    );
}


void Foam::fv::fictitiousDomainTemperatureSource::writeRow
(
    const label timeIndex,
    const scalar time,
    const scalar heatFlow
)
{
    if (timeIndex <= writtenTimeIndex_)
    {
        return;
    }
    writtenTimeIndex_ = timeIndex;
    if (heatFlowFile_.valid())
    {
        heatFlowFile_() << time << ',' << heatFlow << endl;
    }
}


void Foam::fv::fictitiousDomainTemperatureSource::correct(volScalarField& T)
{
    // Before the first addSup of a step T is still the last step's.
    if (mesh_.time().timeIndex() != lastTimeIndex_)
    {
        return;
    }
    pendingHeatFlow_ = heatFlow(T);
    pendingTimeIndex_ = lastTimeIndex_;
}


void Foam::fv::fictitiousDomainTemperatureSource::addSup
(
    fvMatrix<scalar>& eqn,
    const label fieldi
)
{
    const volScalarField& T = eqn.psi();
    const Time& time = mesh_.time();
    const bool newTimeStep = time.timeIndex() != lastTimeIndex_;

    // On the first call of a time step T is the last step's solution: its
    // heat flow, with that step's penalty, before the body moves on.
    if (newTimeStep && lastTimeIndex_ >= 0)
    {
        writeRow(lastTimeIndex_, lastTime_, heatFlow(T));
    }
    lastTimeIndex_ = time.timeIndex();
    lastTime_ = time.value();
    if (newTimeStep && !body_->is_fixed())
    {
        fictitiousDomainMove(*body_, name_, time.value());
        overlapCheck_->check(*body_, time.value());
        fictitiousDomainCopyCoveredFraction(*body_, chi_);
    }
    if (!nodalTemperatureGiven_)
    {
        body_->set_uniform_temperature(bodyTemperature_->value(time.value()));
    }

    lastPenalty_ =
        body_->penalty(penaltyFactor_, time.deltaTValue(), diffusivity_);
    const std::vector<double>& chi = body_->covered_fraction();
    const std::vector<double>& solidTemperature = body_->solid_temperature();

    volScalarField::Internal implicitCoefficient = fictitiousDomainSourceField
    (
        mesh_,
        name_ + ":implicitCoefficient",
        dimensionedScalar(dimless/dimTime, Zero)
    );
    volScalarField::Internal explicitPart = fictitiousDomainSourceField
    (
        mesh_,
        name_ + ":explicitPart",
        dimensionedScalar(T.dimensions()/dimTime, Zero)
    );
    forAll(implicitCoefficient, celli)
    {
        implicitCoefficient[celli] = lastPenalty_[celli]*chi[celli];
        explicitPart[celli] = implicitCoefficient[celli]*solidTemperature[celli];
    }

    // S = r chi T_s - r chi T on the right-hand side.
    eqn += explicitPart;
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

    coupled_ = fictitiousDomainIsCoupled(coeffs_, name_);
    bodyMeshFile_ = coupled_
      ? fileName("coupledSolid")
      : fictitiousDomainBodyMeshFile(mesh_, coeffs_);
    physicalGroup_ = coeffs_.lookupOrDefault<label>("physicalGroup", -1);
    if (coupled_ && coeffs_.found("temperature"))
    {
        FatalIOErrorInFunction(coeffs_)
            << "fvOption " << name_ << ": 'temperature' does not go with "
            << "coupledSolid (the solid's temperatures come from the coupler)"
            << exit(FatalIOError);
    }
    if (!coupled_ && !coeffs_.found("temperature"))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'temperature' (the body's temperature, a Function1 of "
            << "time) not found in fvOption " << name_ << exit(FatalIOError);
    }
    if (!coupled_)
    {
        bodyTemperature_ = Function1<scalar>::New("temperature", coeffs_);
    }

    penaltyFactor_ =
        fictitiousDomainPositiveEntry(coeffs_, name_, "penaltyFactor", 1e6);

    return true;
}
