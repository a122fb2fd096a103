// Explicit instantiation of the 2D system (own translation unit, so that
// the 2D and 3D pair loops compile in parallel)
#include "sphSystemD.C"

template class Foam::SPH::sphSystemD<2>;
