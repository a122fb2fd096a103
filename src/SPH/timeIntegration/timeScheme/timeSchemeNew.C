// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "timeScheme.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::timeScheme> Foam::SPH::timeScheme::New
(
    const dictionary& dict
)
{
    const word modelType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "timeScheme",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<timeScheme> model(cstrIter()(dict));
    dictionaryCheck::allowOnly(dict, model->entries());
    return model;
}
