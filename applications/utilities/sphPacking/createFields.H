// Case dictionaries of sphPacking: constant/sphProperties (dimension, dx,
// kernel, fluid equation of state, cloudName), constant/g (optional) and
// the packing dictionary (system/sphPackingDict or -dict)

IOdictionary sphProperties
(
    IOobject
    (
        "sphProperties",
        runTime.constant(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

const fileName dictPath
(
    args.getOrDefault<fileName>("dict", runTime.system()/"sphPackingDict")
);
IOdictionary packingDict
(
    IOobject
    (
        dictPath.name(),
        dictPath.path().isAbsolute()
      ? dictPath.path()
      : fileName(runTime.path()/dictPath.path()),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

const label dim = sphProperties.get<label>("dimension");
if (dim != 2 && dim != 3)
{
    FatalIOErrorInFunction(sphProperties)
        << "Entry 'dimension' must be 2 or 3, found " << dim
        << exit(FatalIOError);
}
const scalar dx = sphProperties.get<scalar>("dx");
if (!(dx > 0))
{
    FatalIOErrorInFunction(sphProperties)
        << "Entry 'dx' (particle spacing) must be positive, found " << dx
        << exit(FatalIOError);
}
const word cloudName
(
    sphProperties.getOrDefault<word>("cloudName", "particles")
);
autoPtr<SPH::kernel> kernelPtr
(
    SPH::kernel::New(sphProperties.subOrEmptyDict("kernel"), dim)
);
autoPtr<SPH::equationOfState> eos
(
    SPH::equationOfState::New
    (
        sphProperties.subDict("fluid").subDict("equationOfState")
    )
);

vector g(Zero);
{
    IOobject gIO
    (
        "g", runTime.constant(), runTime,
        IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
    );
    if (gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        gIO.readOpt() = IOobject::MUST_READ;
        g = uniformDimensionedVectorField(gIO).value();
    }
}
