#include "fsciUniformAcceleration.H"

#include "addToRunTimeSelectionTable.H"
#include "fvMatrices.H"

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(fsciUniformAcceleration, 0);
    addToRunTimeSelectionTable(option, fsciUniformAcceleration, dictionary);
}
}


Foam::fv::fsciUniformAcceleration::fsciUniformAcceleration
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    cellSetOption(sourceName, modelType, dict, mesh),
    acceleration_("acceleration", dimAcceleration, Zero)
{
    // cellSetOption's constructor ran its own read(); the virtual call there
    // cannot reach this class, so the derived entries are read here.
    read(dict);

    Info<< incrIndent << indent << "- acceleration " << acceleration_.value()
        << " on fields " << fieldNames_ << " in " << cells_.size()
        << " cells" << decrIndent << endl;
}


Foam::tmp<Foam::volVectorField::Internal>
Foam::fv::fsciUniformAcceleration::accelerationField() const
{
    tmp<volVectorField::Internal> tfield
    (
        new volVectorField::Internal
        (
            IOobject
            (
                name_ + ":acceleration",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedVector(acceleration_.dimensions(), Zero)
        )
    );

    UIndirectList<vector>(tfield.ref().field(), cells_) =
        acceleration_.value();

    return tfield;
}


void Foam::fv::fsciUniformAcceleration::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += accelerationField();
}


void Foam::fv::fsciUniformAcceleration::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += rho()*accelerationField();
}


bool Foam::fv::fsciUniformAcceleration::read(const dictionary& dict)
{
    if (!cellSetOption::read(dict))
    {
        return false;
    }

    fieldNames_ = coeffs_.lookupOrDefault<wordList>("fields", wordList(1, "U"));
    applied_.setSize(fieldNames_.size(), false);

    // get<> fails with the dictionary's file and the missing key named.
    acceleration_.value() = coeffs_.get<vector>("acceleration");

    return true;
}
