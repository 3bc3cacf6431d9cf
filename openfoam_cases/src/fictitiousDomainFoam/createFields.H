// pimpleFoam's fields (without MRF) and, when solveTemperature is on in
// constant/transportProperties, the temperature T and its diffusivity DT.

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

singlePhaseTransportModel laminarTransport(U, phi);

autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, laminarTransport)
);

// The energy equation divided by rho c: DT = k/(rho c).
const bool solveTemperature =
    laminarTransport.lookupOrDefault<bool>("solveTemperature", false);

autoPtr<volScalarField> temperature;
dimensionedScalar DT("DT", dimViscosity, Zero);
if (solveTemperature)
{
    DT = dimensionedScalar("DT", dimViscosity, laminarTransport);
    if (!(DT.value() > 0))
    {
        FatalIOErrorInFunction(laminarTransport)
            << "'DT' must be positive when solveTemperature is on, got "
            << DT.value() << exit(FatalIOError);
    }
    Info<< "Reading field T\n" << endl;
    temperature.reset
    (
        new volScalarField
        (
            IOobject
            (
                "T",
                runTime.timeName(),
                mesh,
                IOobject::MUST_READ,
                IOobject::AUTO_WRITE
            ),
            mesh
        )
    );
}

#include "createFvOptions.H"
