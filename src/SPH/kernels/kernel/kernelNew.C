#include "kernel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::SPH::kernel> Foam::SPH::kernel::New
(
    const dictionary& dict,
    const label dim
)
{
    const word modelType(dict.getOrDefault<word>("type", "wendlandC2"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "kernel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<kernel>(cstrIter()(dict, dim));
}
