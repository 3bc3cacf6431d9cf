/*---------------------------------------------------------------------------*\
    fsci: proof that the OpenFOAM development kit built from Debian's source
    package produces libraries that Debian's solvers load and run.

Class
    Foam::fv::fsciUniformAcceleration

Description
    A constant, uniform body acceleration a [m/s^2] added to the momentum
    equation in the selected cells: ddt(U) + ... = a (incompressible,
    kinematic) or ddt(rho U) + ... = rho a (compressible).

    In a fully periodic box at rest the exact solution is U(t) = a t, which
    is what tests/openfoam_devkit/test_fvoption_pimplefoam.py asserts.

Usage
    In system/fvOptions, with libs ("libfsciUniformAcceleration.so") in
    system/controlDict:
    \verbatim
    drive
    {
        type            fsciUniformAcceleration;
        selectionMode   all;
        fields          (U);            // optional, default (U)
        acceleration    (0.3 -0.2 0.1);
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef fsciUniformAcceleration_H
#define fsciUniformAcceleration_H

#include "cellSetOption.H"
#include "dimensionedVector.H"
#include "volFields.H"

namespace Foam
{
namespace fv
{

class fsciUniformAcceleration
:
    public cellSetOption
{
    // The body acceleration, with its dimensions so that fvMatrix checks
    // that it is added to a velocity equation and not to another field's.
    dimensionedVector acceleration_;

    // The acceleration in the selected cells and zero elsewhere.
    tmp<volVectorField::Internal> accelerationField() const;

public:

    TypeName("fsciUniformAcceleration");

    fsciUniformAcceleration
    (
        const word& sourceName,
        const word& modelType,
        const dictionary& dict,
        const fvMesh& mesh
    );

    fsciUniformAcceleration(const fsciUniformAcceleration&) = delete;
    void operator=(const fsciUniformAcceleration&) = delete;

    // Incompressible (kinematic) momentum equation: adds a.
    virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

    // Compressible momentum equation: adds rho a.
    virtual void addSup
    (
        const volScalarField& rho,
        fvMatrix<vector>& eqn,
        const label fieldi
    );

    virtual bool read(const dictionary& dict);
};

} // End namespace fv
} // End namespace Foam

#endif
