/*---------------------------------------------------------------------------*\
    fsci: the fictitious-domain temperature source.

Class
    Foam::fv::fictitiousDomainTemperatureSource

Description
    Holds the temperature at T = T_s on the fluid cells covered by an
    immersed body given as a gmsh mesh: the temperature counterpart of
    fictitiousDomainSource, with the covered fraction chi from the same
    fsci::fluid::FictitiousDomainBody (transfer_lib's exact L2 projection).
    T_s is one constant per body, from the dictionary.

    Kinematic form (the energy equation divided by rho c, as
    scalarTransportFoam solves it with DT = k/(rho c)): the source on the
    right-hand side of TEqn == fvOptions(T) is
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

    Written: the volField <name>:chi (covered fraction) at the write times.
    The body is fixed.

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
        temperature     350;                // T_s of the body
        penaltyFactor   1e6;                // optional, default 1e6
    }
    \endverbatim
    The diffusivity DT of the penalty is read from
    constant/transportProperties.

\*---------------------------------------------------------------------------*/

#ifndef fictitiousDomainTemperatureSource_H
#define fictitiousDomainTemperatureSource_H

#include "fvOption.H"
#include "volFields.H"

#include "fictitious_domain_body.hpp"

#include <memory>

namespace Foam
{
namespace fv
{

class fictitiousDomainTemperatureSource
:
    public option
{
    // Read from the dictionary.
    fileName bodyMeshFile_;
    // Physical group of the body's cells in the gmsh file, -1 for all cells.
    label physicalGroup_;
    scalar bodyTemperature_;
    scalar penaltyFactor_;

    // Thermal diffusivity k/(rho c) for the penalty's diffusive term.
    scalar diffusivity_;

    std::unique_ptr<fsci::fluid::FictitiousDomainBody> body_;

    volScalarField chi_;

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

    // Kinematic energy equation (divided by rho c).
    virtual void addSup(fvMatrix<scalar>& eqn, const label fieldi);

    virtual bool read(const dictionary& dict);
};

} // End namespace fv
} // End namespace Foam

#endif
