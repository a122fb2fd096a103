// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "bodyMotion.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::bodyMotion> Foam::SPH::bodyMotion::New
(
    const word& name,
    const dictionary& dict,
    const label dim
)
{
    const word modelType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "bodyMotion",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<bodyMotion> model(cstrIter()(name, dict, dim));
    dictionaryCheck::allowOnly(dict, model->entries());
    return model;
}


// ************************************************************************* //
