// The temperature equation divided by rho c,
//     dT/dt + div(phi T) - DT laplacian(T) = [2 nu D:D / Cp] + fvOptions(T),
// with the flux of the latest pressure correction. The bracket is the
// viscous dissipation sigma:grad(u) = 2 mu D:D (D the symmetric part of
// grad(u), mu = rho nu; the laminar viscosity), divided by rho c.
{
    volScalarField& T = temperature.ref();

    fvScalarMatrix TEqn
    (
        fvm::ddt(T) + fvm::div(phi, T) - fvm::laplacian(DT, T)
     ==
        fvOptions(T)
    );
    if (viscousDissipation)
    {
        TEqn -=
            2*laminarTransport.nu()*magSqr(symm(fvc::grad(U)))/heatCapacity;
    }

    TEqn.relax();
    fvOptions.constrain(TEqn);
    TEqn.solve();
    fvOptions.correct(T);
}
