// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "equationOfState.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::equationOfState> Foam::SPH::equationOfState::New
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
            "equationOfState",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<equationOfState> model(cstrIter()(dict));
    dictionaryCheck::allowOnly(dict, model->entries());
    return model;
}
