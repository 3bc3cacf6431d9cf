/*---------------------------------------------------------------------------*\
    fsci: fictitiousDomainFoam.

Description
    Transient incompressible laminar (or turbulent) flow with immersed
    bodies, on a static mesh: the PIMPLE algorithm of OpenFOAM's pimpleFoam
    (v1912) plus an optional temperature equation in kinematic form,
        dT/dt + u . grad(T) - DT laplacian(T) = fvOptions(T),
    i.e. rho c (dT/dt + u . grad(T)) - k laplacian(T) = rho c fvOptions(T)
    with DT = k/(rho c). The immersed bodies are fvOptions of
    libfictitiousDomain.so: fictitiousDomainSource on U and
    fictitiousDomainTemperatureSource on T.

    In constant/transportProperties, besides the viscosity model:
    \verbatim
        solveTemperature    yes;    // optional, default no
        DT                  1e-5;   // m^2/s, needed when solveTemperature
    \endverbatim
    With solveTemperature off the solver computes what pimpleFoam computes
    on a static mesh without MRF zones. With it on, T is solved once per
    outer iteration, after the pressure corrections, with their flux.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient incompressible flow with immersed bodies"
        " (fictitious-domain fvOptions) and an optional temperature."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createPimpleControl.H"
    #include "createTimeControls.H"
    #include "initContinuityErrs.H"
    #include "createFields.H"
    #include "CourantNo.H"
    #include "setInitialDeltaT.H"

    turbulence->validate();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        while (pimple.loop())
        {
            // ---- Solid coupling hook -------------------------------------
            // The immersed bodies' data (position, velocity, temperature)
            // are refreshed here, once per outer iteration, before the
            // momentum equation uses them. Today the fictitious-domain
            // fvOptions refresh themselves (they move the body and update
            // the multiplier when the equation asks for their source);
            // fvOptions.correct(U) is the call through which a coupled
            // solid's data will be handed to them.
            fvOptions.correct(U);
            // ---------------------------------------------------------------

            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (solveTemperature)
            {
                #include "TEqn.H"
            }

            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                turbulence->correct();
            }
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}
