// The temperature equation dT/dt + div(phi T) - DT laplacian(T) =
// fvOptions(T), with the flux of the latest pressure correction.
{
    volScalarField& T = temperature.ref();

    fvScalarMatrix TEqn
    (
        fvm::ddt(T) + fvm::div(phi, T) - fvm::laplacian(DT, T)
     ==
        fvOptions(T)
    );

    TEqn.relax();
    fvOptions.constrain(TEqn);
    TEqn.solve();
    fvOptions.correct(T);
}
