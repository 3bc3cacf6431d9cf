/*---------------------------------------------------------------------------*\
    fsci: the fictitious-domain temperature source.

Class
    Foam::fv::fictitiousDomainTemperatureSource

Description
    Holds the temperature at T = T_s on the fluid cells covered by an
    immersed body given as a gmsh mesh: the temperature counterpart of
    fictitiousDomainSource, with the covered fraction chi from the same
    fsci::fluid::FictitiousDomainBody (transfer_lib's exact L2 projection).

    The body moves like fictitiousDomainSource's (the same `motion` block,
    read by the same fictitiousDomainMotion, and the same rule for leaving
    the domain). Its temperature is `temperature`, a Function1 of time (a
    number as before), uniform over the body; a coupled solid hands its nodal
    temperatures to setNodalTemperature instead, and T_s,c is then their L2
    projection, the mean over the covered part of each cell.

    Kinematic form (the energy equation divided by rho c, as
    scalarTransportFoam and fictitiousDomainFoam solve it, DT = k/(rho c)):
    the source on the right-hand side of TEqn == fvOptions(T) is
        S = -r chi (T - T_s)
    added as the implicit part -fvm::Sp(r chi, T) and the explicit part
    r chi T_s, with the penalty
        r = penaltyFactor (1/deltaT + DT/h^2),  h = cell size.

    Plain penalty, no multiplier: unlike the velocity, whose constraint must
    hold exactly for a divergence-free flow, a scalar only needs T_s up to a
    small error, and a large r gives that. In a covered cell the diffusion
    from its neighbours is at most of order DT/h^2 times the temperature
    differences across it, so the steady residual |T - T_s| is about
    1/penaltyFactor of those differences: the default penaltyFactor 1e6
    holds T_s to 1e-6 of them (tests/fictitious_domain measure it), and the
    diagonal then dominates the matrix, which the linear solvers take
    without trouble.

    Reaction: the heat flow from the body into the fluid is the penalty
    source integrated, Q = rho c sum_c V_c r_c chi_c (T_s,c - T_c) (W; with
    rho and Cp from constant/transportProperties, else rho c = 1 and Q in
    K m^3/s). Written per completed time step to
    postProcessing/<name>/<startTime>/heatFlow.csv (time,heat_flow), like
    the force of fictitiousDomainSource: at the start of the next step, and
    for the last step of a run at its end, from the temperature that the
    solver last handed to correct(T) (fictitiousDomainFoam calls it after
    every temperature solve).

    Written: the volField <name>:chi (covered fraction) at the write times.

Usage
    In system/fvOptions, with libs ("libfictitiousDomain.so") in
    system/controlDict:
    \verbatim
    hotWall
    {
        type            fictitiousDomainTemperatureSource;
        fields          (T);                // optional, default (T)
        bodyMesh        "constant/hot.msh"; // relative to the case
        physicalGroup   1;                  // optional: only this group
        temperature     350;                // T_s, K: Function1 of time
        penaltyFactor   1e6;                // optional, default 1e6
        motion          { ... }             // optional, as for
                                            // fictitiousDomainSource
    }
    \endverbatim
    The diffusivity DT of the penalty is read from
    constant/transportProperties (DT, or k/(rho Cp)).

\*---------------------------------------------------------------------------*/

#ifndef fictitiousDomainTemperatureSource_H
#define fictitiousDomainTemperatureSource_H

#include "fvOption.H"
#include "volFields.H"
#include "Function1.H"
#include "OFstream.H"
#include "autoPtr.H"

#include "fictitious_domain_body.hpp"
#include "fictitiousDomainMesh.H"

#include <memory>
#include <vector>

namespace Foam
{
namespace fv
{

class fictitiousDomainTemperatureSource
:
    public option
{
    // Read from the dictionary.
    // The body is the coupler's solid (coupledSolid yes): its nodal
    // temperatures come from the solid, its heat goes back to it.
    bool coupled_;
    fileName bodyMeshFile_;
    // Physical group of the body's cells in the gmsh file, -1 for all cells.
    label physicalGroup_;
    autoPtr<Function1<scalar>> bodyTemperature_;
    scalar penaltyFactor_;

    // Thermal diffusivity k/(rho c) for the penalty's diffusive term.
    scalar diffusivity_;
    // rho c for the heat flow in watts.
    scalar heatCapacity_;

    std::unique_ptr<fsci::fluid::FictitiousDomainBody> body_;
    autoPtr<fictitiousDomainOverlapCheck> overlapCheck_;

    // Set by setNodalTemperature: the body's temperature is no longer the
    // dictionary's.
    bool nodalTemperatureGiven_;

    volScalarField chi_;

    // Time index of the last call of addSup: a new index starts a time step.
    label lastTimeIndex_;
    // The penalty of the last call, for the heat flow of its step.
    std::vector<double> lastPenalty_;
    // The time of that step, the time of its row.
    scalar lastTime_;

    // The heat flow of the current step from its latest temperature
    // (correct), for the row of the last step, which no next step writes.
    scalar pendingHeatFlow_;
    label pendingTimeIndex_;
    // Time index of the last row written: one row per step.
    label writtenTimeIndex_;

    autoPtr<OFstream> heatFlowFile_;

    // rho c times the penalty's heat flow with T, summed over the ranks.
    scalar heatFlow(const volScalarField& T) const;

    // The row of the step with this time index, unless it is written.
    void writeRow(const label timeIndex, const scalar time, const scalar heatFlow);

public:

    TypeName("fictitiousDomainTemperatureSource");

    fictitiousDomainTemperatureSource
    (
        const word& sourceName,
        const word& modelType,
        const dictionary& dict,
        const fvMesh& mesh
    );

    fictitiousDomainTemperatureSource
    (
        const fictitiousDomainTemperatureSource&
    ) = delete;
    void operator=(const fictitiousDomainTemperatureSource&) = delete;

    // Writes the row of the last step (a run that ends normally).
    virtual ~fictitiousDomainTemperatureSource();

    // The coupler's entry: one temperature per node of the body mesh (K),
    // used from now on instead of `temperature`.
    void setNodalTemperature(std::vector<double> temperature);

    // A coupled body: the solid's nodal state and temperatures in, its nodal
    // heat out.
    void attachToCoupler();

    // Kinematic energy equation (divided by rho c).
    virtual void addSup(fvMatrix<scalar>& eqn, const label fieldi);

    // After a temperature solve: the heat flow of the step so far.
    using option::correct;
    virtual void correct(volScalarField& T);

    virtual bool read(const dictionary& dict);
};

} // End namespace fv
} // End namespace Foam

#endif
