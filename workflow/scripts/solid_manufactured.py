"""Manufactured solutions of the solid studies: the body force or heat source
that makes a chosen field exact, derived symbolically from the study file's
expressions, and printed as fsci-solid's muparser expressions.

Expressions in the study files are sympy syntax in x, y (, z) and t
(`sin(pi*x)*y**2`); the printer writes powers as pow(a, b) because
muparser's `^` binds differently from sympy's `**` with a unary minus.
"""

import sympy
from sympy.printing.str import StrPrinter

AXES = sympy.symbols("x y z")
TIME = sympy.Symbol("t")
# What muparser (with deal.II's additions) understands besides numbers and x, y, z, t.
MUPARSER_FUNCTIONS = {"sin", "cos", "tan", "exp", "log", "sinh", "cosh", "tanh", "erfc", "pow"}


class ManufacturedError(ValueError):
    """An expression of a study file that cannot be used (names the key)."""


class MuparserPrinter(StrPrinter):
    def _print_Pow(self, expr):
        return f"pow({self._print(expr.base)}, {self._print(expr.exp)})"

    def _print_Exp1(self, expr):
        return "exp(1)"


def to_muparser(expression: sympy.Expr) -> str:
    return MuparserPrinter().doprint(expression)


def parse(text: str, dim: int, key: str) -> sympy.Expr:
    """A sympy expression in the coordinates of `dim` dimensions and t."""
    allowed = {str(axis): axis for axis in AXES[:dim]} | {"t": TIME, "pi": sympy.pi}
    try:
        expression = sympy.sympify(text, locals=allowed)
    except (sympy.SympifyError, SyntaxError, TypeError) as error:
        raise ManufacturedError(f"key '{key}': '{text}' is not an expression: {error}") from None
    unknown = expression.free_symbols - set(allowed.values())
    if unknown:
        raise ManufacturedError(
            f"key '{key}': '{text}' uses {', '.join(sorted(map(str, unknown)))}; only "
            f"{', '.join(sorted(allowed))} are allowed")
    functions = {type(f).__name__.lower() for f in expression.atoms(sympy.Function)}
    if functions - MUPARSER_FUNCTIONS:
        raise ManufacturedError(
            f"key '{key}': '{text}' uses {', '.join(sorted(functions - MUPARSER_FUNCTIONS))}, "
            "which fsci-solid's expressions do not have")
    return expression


def lame_parameters(youngs_modulus: float, poisson_ratio: float) -> tuple[float, float]:
    """(λ, μ) of the 3D law; fsci-solid's plane strain uses the same."""
    mu = youngs_modulus / (2 * (1 + poisson_ratio))
    lam = youngs_modulus * poisson_ratio / ((1 + poisson_ratio) * (1 - 2 * poisson_ratio))
    return lam, mu


def elastic_body_force(displacement: list[sympy.Expr], youngs_modulus: float,
                       poisson_ratio: float) -> list[sympy.Expr]:
    """f = −∇·σ(u) with σ = 2μ ε(u) + λ tr ε(u) I (plane strain in 2D):
    the body force per unit volume for which u is the static solution."""
    dim = len(displacement)
    # 17 significant digits: the default 15 would round the forcing above double precision.
    lam, mu = (sympy.Float(value, 17) for value in lame_parameters(youngs_modulus, poisson_ratio))
    x = AXES[:dim]
    strain = [[(sympy.diff(displacement[i], x[j]) + sympy.diff(displacement[j], x[i])) / 2
               for j in range(dim)] for i in range(dim)]
    trace = sum(strain[i][i] for i in range(dim))
    stress = [[2 * mu * strain[i][j] + (lam * trace if i == j else 0) for j in range(dim)]
              for i in range(dim)]
    return [-sum(sympy.diff(stress[i][j], x[j]) for j in range(dim))
            for i in range(dim)]


def steady_heat_source(temperature: sympy.Expr, dim: int, conductivity: float,
                       density: float) -> sympy.Expr:
    """q per unit mass with −k ΔT = ρ q: the source for which T is the steady solution."""
    conductivity, density = sympy.Float(conductivity, 17), sympy.Float(density, 17)
    laplacian = sum(sympy.diff(temperature, axis, 2) for axis in AXES[:dim])
    return -conductivity * laplacian / density
