// pimpleFoam's fields (without MRF) and, when solveTemperature is on in
// constant/transportProperties, the temperature T, its diffusivity
// DT = k/(rho Cp) and the viscous-dissipation switch.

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

// A non-positive viscosity is bad input, whatever the model.
if (!(gMin(laminarTransport.nu()().primitiveField()) > 0))
{
    FatalIOErrorInFunction(laminarTransport)
        << "the kinematic viscosity 'nu' must be positive, got min "
        << gMin(laminarTransport.nu()().primitiveField())
        << exit(FatalIOError);
}

// The heat, rho c (dT/dt + u . grad(T)) - k laplacian(T) = S, solved
// divided by rho c: DT = k/(rho c), and the fvOptions' sources are S/(rho c).
const bool solveTemperature =
    laminarTransport.lookupOrDefault<bool>("solveTemperature", false);

// A positive coefficient of constant/transportProperties, SI units (a
// dimensioned entry is checked against `dimensions`).
auto positiveTransportCoefficient =
[&laminarTransport]
(
    const word& keyword,
    const dimensionSet& dimensions,
    const char* meaning
)
{
    if (!laminarTransport.found(keyword))
    {
        FatalIOErrorInFunction(laminarTransport)
            << "'" << keyword << "' (" << meaning << ") is missing: "
            << "solveTemperature needs rho, Cp and k" << exit(FatalIOError);
    }
    const scalar value =
        dimensionedScalar(keyword, dimensions, laminarTransport).value();
    if (!(value > 0))
    {
        FatalIOErrorInFunction(laminarTransport)
            << "'" << keyword << "' (" << meaning << ") must be positive, got "
            << value << exit(FatalIOError);
    }
    return value;
};

autoPtr<volScalarField> temperature;
dimensionedScalar DT("DT", dimViscosity, Zero);
dimensionedScalar heatCapacity("Cp", dimEnergy/dimMass/dimTemperature, Zero);
bool viscousDissipation = false;
if (solveTemperature)
{
    const scalar rho =
        positiveTransportCoefficient("rho", dimDensity, "density, kg/m^3");
    heatCapacity.value() = positiveTransportCoefficient
    (
        "Cp", heatCapacity.dimensions(), "specific heat capacity, J/(kg K)"
    );
    const scalar k = positiveTransportCoefficient
    (
        "k", dimPower/dimLength/dimTemperature,
        "thermal conductivity, W/(m K)"
    );
    DT.value() = k/(rho*heatCapacity.value());
    viscousDissipation =
        laminarTransport.lookupOrDefault<bool>("viscousDissipation", false);
    Info<< "Temperature: rho " << rho << ", Cp " << heatCapacity.value()
        << ", k " << k << ", DT = k/(rho Cp) " << DT.value()
        << ", viscous dissipation " << (viscousDissipation ? "on" : "off")
        << endl;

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
