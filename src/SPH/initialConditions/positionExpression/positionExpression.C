// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "positionExpression.H"
#include "setupChecks.H"
#include "mathematicalConstants.H"
#include "ITstream.H"
#include "StringStream.H"
#include <cctype>
#include <cmath>
#include <cstdlib>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

using Foam::SPH::positionExpression;
typedef positionExpression::op op;
typedef positionExpression::node node;

//- A parse error: the message and the column (0-based) it points to
struct parseError
{
    std::string message;
    size_t column;
};


//- A function: name, operation, number of arguments
struct exprFunction
{
    const char* name;
    op o;
    int nArgs;
};

const exprFunction functions[] =
{
    {"sin", op::sin, 1}, {"cos", op::cos, 1}, {"tan", op::tan, 1},
    {"asin", op::asin, 1}, {"acos", op::acos, 1}, {"atan", op::atan, 1},
    {"sinh", op::sinh, 1}, {"cosh", op::cosh, 1}, {"tanh", op::tanh, 1},
    {"exp", op::exp, 1}, {"log", op::log, 1}, {"log10", op::log10, 1},
    {"sqrt", op::sqrt, 1}, {"sqr", op::sqr, 1}, {"abs", op::abs, 1},
    {"sign", op::sign, 1}, {"floor", op::floor, 1}, {"ceil", op::ceil, 1},
    {"mag", op::mag, 1},
    {"pow", op::pow, 2}, {"atan2", op::atan2, 2}, {"min", op::min, 2},
    {"max", op::max, 2}, {"hypot", op::hypot, 2},
    {"vector", op::makeVector, 3},
    {"pi", op::constant, 0}
};


std::string functionNames()
{
    std::string s;
    for (const exprFunction& f : functions)
    {
        if (!s.empty()) s += ' ';
        s += f.name;
    }
    return s;
}


//- Token kinds
enum class tokenKind { number, ident, symbol, end };

struct exprToken
{
    tokenKind kind;
    std::string text;
    double value;
    size_t column;
};


//- Split the expression into tokens; parseError for a character that
//  belongs to none
std::vector<exprToken> tokenise(const std::string& s)
{
    std::vector<exprToken> toks;
    size_t i = 0;
    const size_t n = s.size();
    while (i < n)
    {
        const unsigned char c = s[i];
        if (std::isspace(c))
        {
            ++i;
        }
        else if (std::isdigit(c) || (c == '.' && i + 1 < n && std::isdigit(s[i + 1])))
        {
            const size_t start = i;
            while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
            if (i < n && s[i] == '.')
            {
                ++i;
                while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
            }
            if (i < n && (s[i] == 'e' || s[i] == 'E'))
            {
                size_t j = i + 1;
                if (j < n && (s[j] == '+' || s[j] == '-')) ++j;
                if (j < n && std::isdigit(static_cast<unsigned char>(s[j])))
                {
                    i = j;
                    while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
                }
                else
                {
                    throw parseError
                    {
                        "a number's exponent needs digits ('1e-3')", j
                    };
                }
            }
            const std::string text(s, start, i - start);
            const double v = std::strtod(text.c_str(), nullptr);
            if (!std::isfinite(v))
            {
                throw parseError{"the number " + text + " is out of range", start};
            }
            if (i < n && (std::isalpha(static_cast<unsigned char>(s[i])) || s[i] == '_'))
            {
                throw parseError
                {
                    "a number followed by a name (write '2*x', not '2x')", i
                };
            }
            toks.push_back({tokenKind::number, text, v, start});
        }
        else if (std::isalpha(c) || c == '_')
        {
            const size_t start = i;
            while
            (
                i < n
             && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')
            )
            {
                ++i;
            }
            toks.push_back({tokenKind::ident, s.substr(start, i - start), 0, start});
        }
        else if (std::string("+-*/^(),").find(char(c)) != std::string::npos)
        {
            toks.push_back({tokenKind::symbol, std::string(1, char(c)), 0, i});
            ++i;
        }
        else
        {
            throw parseError
            {
                std::string("unexpected character '") + char(c)
              + "' (operators: + - * / ^ ( ) ,)",
                i
            };
        }
    }
    toks.push_back({tokenKind::end, "", 0, n});
    return toks;
}


//- The recursive-descent parser: appends the nodes of the tree to nodes
//  (operands before the node that uses them) and returns the root's index
class exprParser
{
    const std::vector<exprToken> toks_;
    size_t k_;
    std::vector<node>& nodes_;

    const exprToken& peek() const { return toks_[k_]; }

    bool isSymbol(const char c) const
    {
        return peek().kind == tokenKind::symbol && peek().text[0] == c;
    }

    std::string describe(const exprToken& t) const
    {
        if (t.kind == tokenKind::end) return "the end of the expression";
        return "'" + t.text + "'";
    }

    int add(const op o, const bool isVector, int a = -1, int b = -1, int c = -1, double v = 0)
    {
        nodes_.push_back({o, isVector, a, b, c, v});
        return int(nodes_.size()) - 1;
    }

    bool vec(const int n) const { return nodes_[n].isVector; }

    static const char* kind(const bool isVector)
    {
        return isVector ? "a vector" : "a scalar";
    }

    int binary(const char sym, const int a, const int b, const size_t column)
    {
        const bool va = vec(a), vb = vec(b);
        switch (sym)
        {
            case '+':
            case '-':
                if (va != vb)
                {
                    throw parseError
                    {
                        std::string("'") + sym + "' of " + kind(va) + " and "
                      + kind(vb) + " (both must be scalars or both vectors)",
                        column
                    };
                }
                return add(sym == '+' ? op::add : op::subtract, va, a, b);
            case '*':
                if (va && vb)
                {
                    throw parseError
                    {
                        "'*' of two vectors (multiply a vector by a scalar;"
                        " there is no vector product here)",
                        column
                    };
                }
                return add(op::multiply, va || vb, a, b);
            case '/':
                if (vb)
                {
                    throw parseError{"'/' by a vector (divide by a scalar)", column};
                }
                return add(op::divide, va, a, b);
            default:
                if (va || vb)
                {
                    throw parseError{"'^' of a vector (powers of scalars only)", column};
                }
                return add(op::power, false, a, b);
        }
    }

    int expr()
    {
        int a = term();
        while (isSymbol('+') || isSymbol('-'))
        {
            const exprToken t = peek();
            ++k_;
            const int b = term();
            a = binary(t.text[0], a, b, t.column);
        }
        return a;
    }

    int term()
    {
        int a = unary();
        while (isSymbol('*') || isSymbol('/'))
        {
            const exprToken t = peek();
            ++k_;
            const int b = unary();
            a = binary(t.text[0], a, b, t.column);
        }
        return a;
    }

    int unary()
    {
        if (isSymbol('-'))
        {
            ++k_;
            const int a = unary();
            return add(op::negate, vec(a), a);
        }
        if (isSymbol('+'))
        {
            ++k_;
            return unary();
        }
        return power();
    }

    int power()
    {
        const int a = primary();
        if (isSymbol('^'))
        {
            const exprToken t = peek();
            ++k_;
            const int b = unary();
            return binary('^', a, b, t.column);
        }
        return a;
    }

    void expect(const char c, const std::string& why)
    {
        if (!isSymbol(c))
        {
            throw parseError
            {
                std::string("expected '") + c + "' " + why + ", found "
              + describe(peek()),
                peek().column
            };
        }
        ++k_;
    }

    int call(const exprToken& name)
    {
        const exprFunction* f = nullptr;
        for (const exprFunction& g : functions)
        {
            if (name.text == g.name) f = &g;
        }
        if (!f)
        {
            throw parseError
            {
                "unknown function '" + name.text + "' (valid: "
              + functionNames() + ")",
                name.column
            };
        }
        ++k_;   // '('
        std::vector<int> args;
        std::vector<size_t> columns;
        if (!isSymbol(')'))
        {
            for (;;)
            {
                columns.push_back(peek().column);
                args.push_back(expr());
                if (!isSymbol(',')) break;
                ++k_;
            }
        }
        expect(')', "after the arguments of " + name.text);
        if (int(args.size()) != f->nArgs)
        {
            throw parseError
            {
                "function '" + name.text + "' takes " + std::to_string(f->nArgs)
              + " argument" + (f->nArgs == 1 ? "" : "s") + ", found "
              + std::to_string(args.size()),
                name.column
            };
        }
        if (f->nArgs == 0)
        {
            return add(op::constant, false, -1, -1, -1, Foam::constant::mathematical::pi);
        }
        if (f->o == op::mag)
        {
            return add(op::mag, false, args[0]);
        }
        for (size_t j = 0; j < args.size(); ++j)
        {
            if (vec(args[j]))
            {
                throw parseError
                {
                    "argument " + std::to_string(j + 1) + " of " + name.text
                  + " is a vector, a scalar is needed",
                    columns[j]
                };
            }
        }
        if (f->o == op::makeVector)
        {
            return add(op::makeVector, true, args[0], args[1], args[2]);
        }
        return add(f->o, false, args[0], f->nArgs > 1 ? args[1] : -1);
    }

    int primary()
    {
        const exprToken t = peek();
        if (t.kind == tokenKind::number)
        {
            ++k_;
            return add(op::constant, false, -1, -1, -1, t.value);
        }
        if (isSymbol('('))
        {
            ++k_;
            const int a = expr();
            expect(')', "to close the '(' at column " + std::to_string(t.column + 1));
            return a;
        }
        if (t.kind == tokenKind::ident)
        {
            ++k_;
            if (isSymbol('('))
            {
                return call(t);
            }
            if (t.text == "x") return add(op::varX, false);
            if (t.text == "y") return add(op::varY, false);
            if (t.text == "z") return add(op::varZ, false);
            if (t.text == "pi")
            {
                return add(op::constant, false, -1, -1, -1, Foam::constant::mathematical::pi);
            }
            for (const exprFunction& f : functions)
            {
                if (t.text == f.name)
                {
                    throw parseError
                    {
                        "function '" + t.text + "' without its arguments in"
                        " parentheses",
                        t.column
                    };
                }
            }
            throw parseError
            {
                "unknown variable '" + t.text + "' (valid: x y z pi)",
                t.column
            };
        }
        throw parseError
        {
            "expected a number, a variable (x y z pi), a function or '(',"
            " found " + describe(t),
            t.column
        };
    }

public:

    exprParser(const std::string& s, std::vector<node>& nodes)
    :
        toks_(tokenise(s)),
        k_(0),
        nodes_(nodes)
    {}

    void parse()
    {
        if (peek().kind == tokenKind::end)
        {
            throw parseError{"the expression is empty", 0};
        }
        expr();
        if (peek().kind != tokenKind::end)
        {
            throw parseError
            {
                "unexpected " + describe(peek()) + " after a complete"
                " expression (a missing operator?)",
                peek().column
            };
        }
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::positionExpression::positionExpression
(
    const dictionary& dict,
    const word& key,
    const bool wantVector,
    const string& what
)
:
    dict_(dict),
    key_(key),
    what_(what)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    const char* example =
        wantVector ? "\"vector(-100*y, 100*x, 0)\"" : "\"5000*(1 - x*x - y*y)\"";
    if (!e)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' (the expression, a quoted string such as "
            << key << ' ' << example << ";) of " << what.c_str()
            << " not found in " << dict.name() << exit(FatalIOError);
    }
    const ITstream* is = e->isStream() ? &e->stream() : nullptr;
    if (!is || is->size() != 1 || !(*is)[0].isString())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' of " << what.c_str() << " in "
            << dict.name() << " must be one quoted string, e.g. " << key << ' '
            << example << ";" << exit(FatalIOError);
    }
    text_ = (*is)[0].stringToken();

    // (strtod of 1e999 raises an overflow: not a SIGFPE)
    setupChecks::fpeTrapPause pause;
    try
    {
        exprParser(text_, nodes_).parse();
    }
    catch (const parseError& err)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' of " << what.c_str() << " in "
            << dict.name() << ": " << err.message.c_str() << ", at column "
            << err.column + 1 << ":" << nl
            << "    " << text_.c_str() << nl
            << "    " << std::string(err.column, ' ').c_str() << '^'
            << exit(FatalIOError);
    }
    if (isVector() != wantVector)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' of " << what.c_str() << " in "
            << dict.name() << ": \"" << text_.c_str() << "\" is "
            << (isVector() ? "a vector" : "a scalar") << ", "
            << (wantVector ? "a vector is needed, e.g. " : "a scalar is needed, e.g. ")
            << example << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::SPH::positionExpression::evalScalar
(
    const int n,
    const point& x
) const
{
    const node& nd = nodes_[n];
    switch (nd.o)
    {
        case op::constant: return nd.value;
        case op::varX: return x.x();
        case op::varY: return x.y();
        case op::varZ: return x.z();
        case op::negate: return -evalScalar(nd.a, x);
        case op::add: return evalScalar(nd.a, x) + evalScalar(nd.b, x);
        case op::subtract: return evalScalar(nd.a, x) - evalScalar(nd.b, x);
        case op::multiply: return evalScalar(nd.a, x)*evalScalar(nd.b, x);
        case op::divide: return evalScalar(nd.a, x)/evalScalar(nd.b, x);
        case op::power:
        case op::pow:
            return std::pow(evalScalar(nd.a, x), evalScalar(nd.b, x));
        case op::sin: return std::sin(evalScalar(nd.a, x));
        case op::cos: return std::cos(evalScalar(nd.a, x));
        case op::tan: return std::tan(evalScalar(nd.a, x));
        case op::asin: return std::asin(evalScalar(nd.a, x));
        case op::acos: return std::acos(evalScalar(nd.a, x));
        case op::atan: return std::atan(evalScalar(nd.a, x));
        case op::sinh: return std::sinh(evalScalar(nd.a, x));
        case op::cosh: return std::cosh(evalScalar(nd.a, x));
        case op::tanh: return std::tanh(evalScalar(nd.a, x));
        case op::exp: return std::exp(evalScalar(nd.a, x));
        case op::log: return std::log(evalScalar(nd.a, x));
        case op::log10: return std::log10(evalScalar(nd.a, x));
        case op::sqrt: return std::sqrt(evalScalar(nd.a, x));
        case op::sqr:
        {
            const scalar v = evalScalar(nd.a, x);
            return v*v;
        }
        case op::abs: return std::abs(evalScalar(nd.a, x));
        case op::sign:
        {
            const scalar v = evalScalar(nd.a, x);
            return v > 0 ? 1 : (v < 0 ? -1 : 0);
        }
        case op::floor: return std::floor(evalScalar(nd.a, x));
        case op::ceil: return std::ceil(evalScalar(nd.a, x));
        case op::mag:
            return nodes_[nd.a].isVector
              ? Foam::mag(evalVector(nd.a, x))
              : std::abs(evalScalar(nd.a, x));
        case op::atan2:
            return std::atan2(evalScalar(nd.a, x), evalScalar(nd.b, x));
        case op::min:
            return std::fmin(evalScalar(nd.a, x), evalScalar(nd.b, x));
        case op::max:
            return std::fmax(evalScalar(nd.a, x), evalScalar(nd.b, x));
        case op::hypot:
            return std::hypot(evalScalar(nd.a, x), evalScalar(nd.b, x));
        case op::makeVector:
            break;
    }
    FatalErrorInFunction
        << "Internal error: scalar evaluation of a vector node"
        << abort(FatalError);
    return 0;
}


Foam::vector Foam::SPH::positionExpression::evalVector
(
    const int n,
    const point& x
) const
{
    const node& nd = nodes_[n];
    switch (nd.o)
    {
        case op::negate: return -evalVector(nd.a, x);
        case op::add: return evalVector(nd.a, x) + evalVector(nd.b, x);
        case op::subtract: return evalVector(nd.a, x) - evalVector(nd.b, x);
        case op::multiply:
            return nodes_[nd.a].isVector
              ? vector(evalVector(nd.a, x)*evalScalar(nd.b, x))
              : vector(evalScalar(nd.a, x)*evalVector(nd.b, x));
        case op::divide: return evalVector(nd.a, x)/evalScalar(nd.b, x);
        case op::makeVector:
            return vector
            (
                evalScalar(nd.a, x), evalScalar(nd.b, x), evalScalar(nd.c, x)
            );
        default:
            break;
    }
    FatalErrorInFunction
        << "Internal error: vector evaluation of a scalar node"
        << abort(FatalError);
    return Zero;
}


void Foam::SPH::positionExpression::notFinite
(
    const point& x,
    const string& v,
    const label nBad
) const
{
    FatalIOErrorInFunction(dict_)
        << "Entry '" << key_ << "' of " << what_.c_str() << " in "
        << dict_.name() << ": \"" << text_.c_str() << "\" is not finite ("
        << v.c_str() << ") at the particle at " << x << " (x y z [m]); "
        << nBad << " particle" << (nBad == 1 ? "" : "s")
        << " of the region get a value that is not finite"
        << exit(FatalIOError);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField> Foam::SPH::positionExpression::scalarValues
(
    const UList<point>& x
) const
{
    // log(0), 0/0, sqrt(-1): values to report, not a SIGFPE
    setupChecks::fpeTrapPause pause;
    const int root = int(nodes_.size()) - 1;
    auto tv = tmp<scalarField>::New(x.size());
    scalarField& v = tv.ref();
    label nBad = 0, firstBad = -1;
    forAll(x, i)
    {
        v[i] = evalScalar(root, x[i]);
        if (!std::isfinite(v[i]))
        {
            if (!nBad) firstBad = i;
            ++nBad;
        }
    }
    if (nBad)
    {
        OStringStream os;
        os << v[firstBad];
        notFinite(x[firstBad], os.str(), nBad);
    }
    return tv;
}


Foam::tmp<Foam::vectorField> Foam::SPH::positionExpression::vectorValues
(
    const UList<point>& x
) const
{
    setupChecks::fpeTrapPause pause;
    const int root = int(nodes_.size()) - 1;
    auto tv = tmp<vectorField>::New(x.size());
    vectorField& v = tv.ref();
    label nBad = 0, firstBad = -1;
    forAll(x, i)
    {
        v[i] = evalVector(root, x[i]);
        const vector& u = v[i];
        if (!std::isfinite(u.x()) || !std::isfinite(u.y()) || !std::isfinite(u.z()))
        {
            if (!nBad) firstBad = i;
            ++nBad;
        }
    }
    if (nBad)
    {
        OStringStream os;
        os << v[firstBad];
        notFinite(x[firstBad], os.str(), nBad);
    }
    return tv;
}


// ************************************************************************* //
