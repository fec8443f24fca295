"""The state options shared by the single-state commands (``coefficients``, ``modes``,
``onsager``) and the one-line error of the command line.

Validation follows the API exactly (:mod:`granmix.inputs`, :mod:`granmix.models`): the same
rules, ranges and messages.
"""

from __future__ import annotations

import functools
import inspect
from dataclasses import dataclass
from typing import Optional

import typer

from .. import __version__
from ..api import evaluate
from ..inputs import resolve_restitution, validate_scalar
from ..models import MODELS, Approximation

__all__ = ["InputError", "fail", "State", "state_inputs", "with_state_options", "approximation_model",
           "with_approximation_options"]


class InputError(Exception):
    """A user error that is reported as one line with exit code 2."""


def fail(message: str) -> None:
    raise InputError(message)


# ---- the state options shared by every single-state command ------------------------------

_STATE_OPTIONS = (
    # name, default, flag, help
    ("mass_ratio", ..., "--mass-ratio", "m1/m2 > 0"),
    ("size_ratio", ..., "--size-ratio", "sigma1/sigma2 > 0"),
    ("x1", ..., "--x1", "mole fraction of species 1, in (0, 1)"),
    ("alpha", None, "--alpha", "common restitution coefficient, in (0, 1]"),
    ("alpha11", None, "--alpha11", "restitution 1-1, in (0, 1]"),
    ("alpha22", None, "--alpha22", "restitution 2-2, in (0, 1]"),
    ("alpha12", None, "--alpha12", "restitution 1-2, in (0, 1]"),
    ("m2", "1", "--m2", "mass of species 2 (unit of mass)"),
    ("sigma2", "1", "--sigma2", "diameter of species 2 (unit of length)"),
    ("n", "1", "--n", "total number density"),
    ("T", "1", "--T", "temperature, k_B = 1"),
)


def _input_parameters():
    P = inspect.Parameter
    params = []
    for name, default, flag, help_ in _STATE_OPTIONS:
        annotation = Optional[str] if default is None else str
        params.append(P(name, P.KEYWORD_ONLY, annotation=annotation,
                        default=typer.Option(default, flag, metavar="FLOAT", help=help_)))
    return params


def _approximation_parameters():
    """The approximation options of every command that evaluates the theory."""
    P = inspect.Parameter
    return [
        P("model", P.KEYWORD_ONLY, annotation=Optional[str],
          default=typer.Option(None, "--model", metavar="NAME",
                               help="named approximation: " + ", ".join(MODELS) + " (default GMD06)")),
        P("dimension", P.KEYWORD_ONLY, annotation=Optional[int],
          default=typer.Option(None, "--dimension", "-d", help="3 (spheres, default) or 2 (disks)")),
        P("sonine_order", P.KEYWORD_ONLY, annotation=Optional[int],
          default=typer.Option(None, "--sonine-order", metavar="N",
                               help="Chapman-Enskog truncation: N = 1..40 Sonine polynomials per species for "
                                    "every flux (default: the GMD06 scheme)")),
        P("hcs_order", P.KEYWORD_ONLY, annotation=Optional[int],
          default=typer.Option(None, "--hcs-order",
                               help="HCS: 1 = cumulants c_i (default), 0 = Maxwellian, K = 2..4: Sonine "
                                    "coefficients a_2..a_(K+1)")),
        P("hcs_closure", P.KEYWORD_ONLY, annotation=Optional[str],
          default=typer.Option(None, "--hcs-closure", metavar="NAME",
                               help="closure of the HCS moment equations: linear, quadratic, full "
                                    "(default: linear for --hcs-order <= 1, else full)")),
        P("cumulants", P.KEYWORD_ONLY, annotation=Optional[bool],
          default=typer.Option(None, "--cumulants/--no-cumulants",
                               help="alias of --hcs-order 1/0 (include the HCS cumulants c_i)")),
        P("equipartition", P.KEYWORD_ONLY, annotation=bool,
          default=typer.Option(False, "--equipartition", help="force T1 = T2 (gamma = 1)")),
    ]


def _state_parameters():
    return _input_parameters() + _approximation_parameters()


_APPROXIMATION_NAMES = ("model", "dimension", "sonine_order", "hcs_order", "hcs_closure", "cumulants",
                        "equipartition")
_OPTION_OF = {name: "--" + name.replace("_", "-") for name in _APPROXIMATION_NAMES}


def approximation_model(model=None, dimension=None, sonine_order=None, hcs_order=None, hcs_closure=None,
                        cumulants=None, equipartition=False) -> Approximation:
    """The :class:`~granmix.models.Approximation` of the command-line options; an invalid or
    contradictory option is a one-line error naming the option (``--sonine-order``, ...)."""
    try:
        return Approximation.resolve(model, dimension=dimension, hcs_order=hcs_order, hcs_closure=hcs_closure,
                                     sonine_order=sonine_order, cumulants=cumulants,
                                     equipartition=equipartition or None)
    except ValueError as exc:
        message = " " + str(exc)
        for given, option in (("cumulants=True", "--cumulants"), ("cumulants=False", "--no-cumulants"),
                              ("equipartition=True", "--equipartition")):
            message = message.replace(f" {given} ", f" {option} ")
        for name, option in _OPTION_OF.items():
            message = message.replace(f"invalid {name}=", f"invalid {option}=").replace(f" {name}=", f" {option}=")
        fail(message[1:])


def with_approximation_options(fn):
    """Give a command the approximation options (``--model``, ``--dimension``, ``--sonine-order``,
    ``--hcs-order``, ``--hcs-closure``, ``--cumulants``, ``--equipartition``) in place of its
    ``**approximation`` parameter; :func:`approximation_model` validates them."""
    own = [p for p in inspect.signature(fn).parameters.values() if p.kind != inspect.Parameter.VAR_KEYWORD]
    names = [p.name for p in _approximation_parameters()]

    @functools.wraps(fn)
    def command(**kwargs):
        approximation = {k: kwargs.pop(k) for k in names}
        return fn(**kwargs, **approximation)

    command.__signature__ = inspect.Signature(own + _approximation_parameters())
    return command


@dataclass
class State:
    """A validated state point and approximation, as given on the command line."""

    inputs: dict
    model: Approximation

    @property
    def dimension(self) -> int:
        return self.model.dimension

    def evaluate(self, truncation_error: bool = False):
        if truncation_error and (self.model.sonine_order or 0) < 2:
            fail("--truncation-error needs --sonine-order >= 2 (the estimate is the change from order N - 1)")
        return evaluate(**self.inputs, model=self.model, errors="raise", truncation_error=truncation_error)

    def approximation(self) -> dict:
        m = self.model
        return {"model": m.name, "dimension": m.dimension, "sonine_order": m.attrs()["sonine_order"],
                "hcs_order": m.hcs_order, "hcs_closure": m.hcs_closure, "cumulants": m.cumulants,
                "equipartition": m.equipartition}

    def payload(self, result, **fields) -> dict:
        """JSON header of a command's output: inputs, approximation, status; then ``fields``."""
        return {"inputs": self.inputs, "approximation": self.approximation(),
                "status": str(result["status_text"].values), "status_code": int(result["status"]), **fields}

    def title(self) -> str:
        i = self.inputs
        return (f"granmix {__version__}: mu={i['mass_ratio']:g} omega={i['size_ratio']:g} x1={i['x1']:g} "
                f"alpha11={i['alpha11']:g} alpha22={i['alpha22']:g} alpha12={i['alpha12']:g}  "
                f"({self.model.name})")


def state_inputs(mass_ratio, size_ratio, x1, alpha, alpha11, alpha22, alpha12, m2, sigma2, n, T, model, dimension,
                 hcs_order, hcs_closure, sonine_order, cumulants, equipartition) -> State:
    """Validate the state options (one-line errors naming the parameter and its range).

    The rules are those of the API (:mod:`granmix.inputs`, :mod:`granmix.models`): ``--alpha``
    or all three of ``--alpha11/--alpha22/--alpha12``; the first invalid option (in the order
    of :data:`granmix.inputs.INPUT_NAMES`) is reported.
    """
    try:
        alphas, names = resolve_restitution(alpha, alpha11, alpha22, alpha12, option_prefix="--")
        raw = dict(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1, **alphas, m2=m2, sigma2=sigma2, n=n, T=T)
        inputs = {k: validate_scalar(names.get(k, k), v, spec_name=k) for k, v in raw.items()}
    except ValueError as exc:
        fail(str(exc))
    approx = approximation_model(model, dimension, sonine_order, hcs_order, hcs_closure, cumulants, equipartition)
    return State(inputs, approx)


def with_state_options(fn):
    """Give a command the state options; it receives them validated as ``state: State``."""
    names = [p.name for p in _state_parameters()]
    own = [p.replace(kind=inspect.Parameter.KEYWORD_ONLY)
           for p in inspect.signature(fn).parameters.values() if p.name != "state"]

    @functools.wraps(fn)
    def command(**kwargs):
        state = state_inputs(**{k: kwargs.pop(k) for k in names})
        return fn(state=state, **kwargs)

    command.__signature__ = inspect.Signature(_state_parameters() + own)
    return command
