/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::kernel

Description
    Abstract base of the SPH smoothing kernels W(r; h): radial, non-negative,
    compactly supported (W = 0 for r >= qMax h), normalised so that
    integral W dV = 1 in the run's dimension (2 or 3).

    The virtual functions serve set-up, diagnostics and tests.  Hot loops do
    not call them: kernelDispatch.H turns kind() into a compile-time kernel
    functor (kernelEval<Function, D>) once per loop, so the pair loops are
    template instantiations with the kernel inlined.

Usage
    Sub-dictionary \c kernel of constant/sphProperties:
    \verbatim
    kernel
    {
        type    wendlandC2;   // wendlandC2 | wendlandC4 | cubicSpline
                              // | quinticSpline | gaussian
        hdx     2.0;          // smoothing length over particle spacing
    }
    \endverbatim

    \table
        Property | Description                           | Required | Default
        type     | kernel name (run-time selected)       | no  | wendlandC2
        hdx      | h/dx, smoothing length / spacing [-]  | no  | 2.0

    The default h/dx = 2 (support 4 dx, about 50 neighbours in 2D) is where
    the Wendland kernels' lattice sums are within 0.2 % of their continuous
    values and a square lattice under pressure stays stable; at h/dx = 1.3
    Gamma is 1.0105 on a lattice, the Morris Laplacian 2.6 % low and a
    hydrostatic tank at rest does not settle (see tests/cases).
    \endtable

SourceFiles
    kernel.C
    kernelNew.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_kernel_H
#define SPH_kernel_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Kernel identities used for compile-time dispatch
enum class kernelKind
{
    wendlandC2,
    wendlandC4,
    cubicSpline,
    quinticSpline,
    gaussian
};


class kernel
{
protected:

    //- Spatial dimension (2 or 3)
    const label dim_;

    //- Smoothing length over particle spacing
    scalar hdx_;

public:

    //- Runtime type information
    TypeName("kernel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        kernel,
        dictionary,
        (const dictionary& dict, const label dim),
        (dict, dim)
    );


    // Constructors

        kernel(const dictionary& dict, const label dim);

        //- Select from the 'type' entry of dict (default wendlandC2).
        //  An unknown name is a FatalIOError listing the valid names.
        static autoPtr<kernel> New(const dictionary& dict, const label dim);


    virtual ~kernel() = default;


    // Member Functions

        label dim() const { return dim_; }

        scalar hdx() const { return hdx_; }

        //- Identity for the compile-time dispatch
        virtual kernelKind kind() const = 0;

        //- The entries its dictionary may hold: any other is refused by
        //  New() (a misspelled keyword must not leave a default in use)
        virtual wordList entries() const;

        //- Support radius over h
        virtual scalar qMax() const = 0;

        //- Support radius [m] for smoothing length h
        scalar support(const scalar h) const { return qMax()*h; }

        //- Kernel value W(r; h) [1/m^dim]
        virtual scalar W(const scalar r, const scalar h) const = 0;

        //- Radial derivative dW/dr [1/m^(dim+1)]
        virtual scalar dWdr(const scalar r, const scalar h) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
