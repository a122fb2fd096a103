/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::positionExpression

Description
    A scalar or vector function of the position x, y, z, read from a string
    entry of a set-up dictionary, e.g.

        U   "vector(-100*x, 100*y, 0)";
        p   "5000*(1 - x*x - y*y)";

    and evaluated at points (the particles of a region).  Recursive-descent
    parser, checked once when read: the expression becomes a tree of typed
    nodes (scalar or vector), so a type error is found before any particle
    is made.

    Grammar (usual precedence; ^ binds tighter than a unary sign and is
    right-associative: -x^2 = -(x^2), 2^3^2 = 2^9):

        expr    = term { (+|-) term }
        term    = unary { (*|/) unary }
        unary   = (+|-) unary | power
        power   = primary [ ^ unary ]
        primary = number | variable | function ( args ) | ( expr )

    Numbers: 1, 2.5, .5, 1e-3.  Variables: x, y, z (the point's
    coordinates [m]) and pi.  Functions of a scalar: sin cos tan asin acos
    atan sinh cosh tanh exp log (natural) log10 sqrt sqr abs sign floor
    ceil; of two scalars: pow atan2 min max hypot; mag of a scalar or a
    vector; vector(a, b, c) makes a vector; pi() is pi (OpenFOAM's
    fieldExpr spelling).  Operators: + - of two scalars or two vectors,
    * of two scalars or a scalar and a vector, / by a scalar, ^ of two
    scalars.

    OpenFOAM v1912's own expression parser (Foam::expressions::fieldExpr)
    was the first choice; it is not used because in v1912 it has no '^'
    power (the token is a bit-wise xor), no abs, pi only as pi(), its field
    variables can only be set through a protected table, and its errors
    (a FatalError "Syntax error" or "Object q does not exist") name neither
    the entry nor the column.

    Errors, each a FatalIOError in the dictionary that holds the entry,
    naming the entry, what it belongs to and the file: the entry missing or
    not a quoted string, a syntax error (the expression is shown with a
    caret under the column), an unknown variable or function (the valid
    ones listed), a wrong number of arguments, an operation on the wrong
    types (a vector added to a scalar, ...), a scalar where a vector is
    needed or the reverse, and (evaluate) a value that is not finite at a
    point (the point and the value named).

Usage
    \verbatim
    SPH::positionExpression U(velocityDict, "U", true, "the velocity of region column");
    const vectorField u(U.vectorValues(points));
    \endverbatim

SourceFiles
    positionExpression.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_positionExpression_H
#define SPH_positionExpression_H

#include "dictionary.H"
#include "pointField.H"
#include "scalarField.H"
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class positionExpression
{
public:

    //- The operations of the tree
    enum class op : unsigned char
    {
        constant, varX, varY, varZ,
        negate, add, subtract, multiply, divide, power,
        sin, cos, tan, asin, acos, atan, sinh, cosh, tanh,
        exp, log, log10, sqrt, sqr, abs, sign, floor, ceil, mag,
        pow, atan2, min, max, hypot,
        makeVector
    };

    //- A node: its operation, whether it is a vector, its operands
    //  (indices of nodes, -1 for none) and, for constants, its value
    struct node
    {
        op o;
        bool isVector;
        int a, b, c;
        scalar value;
    };


private:

    // Private Data

        //- The dictionary that holds the entry (for error messages)
        const dictionary& dict_;

        //- The entry's keyword
        const word key_;

        //- What the entry belongs to ("the velocity of region column")
        const string what_;

        //- The expression as written
        std::string text_;

        //- The tree; the root is the last node
        std::vector<node> nodes_;


    // Private Member Functions

        scalar evalScalar(const int n, const point& x) const;
        vector evalVector(const int n, const point& x) const;

        //- FatalIOError for the value v (not finite) at point x
        void notFinite(const point& x, const string& v, const label nBad)
            const;


public:

    // Constructors

        //- Read and parse entry key of dict (a quoted string); its value
        //  must be a vector if wantVector, else a scalar; what names the
        //  owner of the entry in error messages
        positionExpression
        (
            const dictionary& dict,
            const word& key,
            const bool wantVector,
            const string& what
        );

        positionExpression(const positionExpression&) = delete;
        void operator=(const positionExpression&) = delete;


    // Member Functions

        //- The expression as written
        const std::string& text() const { return text_; }

        //- Is the value a vector?
        bool isVector() const { return nodes_.back().isVector; }

        //- The values at the points (a scalar expression); FatalIOError
        //  for a value that is not finite
        tmp<scalarField> scalarValues(const UList<point>& x) const;

        //- The values at the points (a vector expression); FatalIOError
        //  for a value that is not finite
        tmp<vectorField> vectorValues(const UList<point>& x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
