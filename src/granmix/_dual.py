r"""Dual numbers with two tangent directions: exact first derivatives by forward differentiation.

A :class:`Dual` ``v + d1 e1 + d2 e2`` (with :math:`e_ie_j = 0`) carries a value and its
derivatives along two directions through any branch-free formula written with ``+ - * /``,
``**`` and ``np.sqrt`` / ``np.exp`` / ``np.log`` -- the formulas of :mod:`granmix.theory` are
written that way (:func:`granmix._jit.jitable`), so ``f(Dual(x, 1, 0), Dual(y, 0, 1))`` returns
``f`` with its two partial derivatives, exact to rounding (no truncation error, no step).

It replaces the complex step :math:`\mathrm{Im}\,f(x + ih)/h` (which is also exact to
rounding) where speed matters: one evaluation gives both partials, and a dual square root
or quotient costs one square root and one division, where the complex ones cost several.

The class works in plain Python (``np.sqrt`` of a ``Dual`` dispatches to :meth:`Dual.sqrt`)
and inside numba-compiled code, where it is a value type of three float64 (no allocation).

>>> x = Dual(4.0, 1.0, 0.0)
>>> y = Dual(2.0, 0.0, 1.0)
>>> f = np.sqrt(x) * y + x / y      # f = sqrt(x) y + x/y
>>> f.v, f.d1, f.d2                 # f, df/dx = y/(2 sqrt x) + 1/y, df/dy = sqrt x - x/y^2
(6.0, 1.0, 1.0)
"""

from __future__ import annotations

import math
import operator

import numpy as np
from numba import types
from numba.core import cgutils
from numba.extending import (
    NativeValue,
    box,
    lower_builtin,
    make_attribute_wrapper,
    models,
    overload,
    register_model,
    type_callable,
    typeof_impl,
    unbox,
)

__all__ = ["Dual"]


class Dual:
    """``v + d1 e1 + d2 e2``: a value and its derivatives along two directions (floats)."""

    __slots__ = ("v", "d1", "d2")

    def __init__(self, v, d1=0.0, d2=0.0):
        self.v = float(v)
        self.d1 = float(d1)
        self.d2 = float(d2)

    def __repr__(self):
        return f"Dual({self.v!r}, {self.d1!r}, {self.d2!r})"

    # Python arithmetic (the compiled versions are the overloads below)
    def __add__(self, o):
        if isinstance(o, Dual):
            return Dual(self.v + o.v, self.d1 + o.d1, self.d2 + o.d2)
        return Dual(self.v + o, self.d1, self.d2)

    __radd__ = __add__

    def __sub__(self, o):
        if isinstance(o, Dual):
            return Dual(self.v - o.v, self.d1 - o.d1, self.d2 - o.d2)
        return Dual(self.v - o, self.d1, self.d2)

    def __rsub__(self, o):
        return Dual(o - self.v, -self.d1, -self.d2)

    def __mul__(self, o):
        if isinstance(o, Dual):
            return Dual(self.v * o.v, self.d1 * o.v + self.v * o.d1, self.d2 * o.v + self.v * o.d2)
        return Dual(self.v * o, self.d1 * o, self.d2 * o)

    __rmul__ = __mul__

    def __truediv__(self, o):
        if isinstance(o, Dual):
            r = 1.0 / o.v
            q = self.v * r
            return Dual(q, (self.d1 - q * o.d1) * r, (self.d2 - q * o.d2) * r)
        r = 1.0 / o
        return Dual(self.v * r, self.d1 * r, self.d2 * r)

    def __rtruediv__(self, o):
        r = 1.0 / self.v
        q = o * r
        return Dual(q, -q * r * self.d1, -q * r * self.d2)

    def __neg__(self):
        return Dual(-self.v, -self.d1, -self.d2)

    def __pos__(self):
        return self

    def __pow__(self, p):
        if isinstance(p, Dual):
            return np.exp(p * np.log(self))
        vp = self.v ** p
        g = p * self.v ** (p - 1)
        return Dual(vp, g * self.d1, g * self.d2)

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        # NumPy scalars and ufuncs meet a Dual in plain Python: np.float64(2) * Dual, np.sqrt(Dual)
        op = _UFUNCS.get(ufunc)
        if method != "__call__" or kwargs or op is None:
            return NotImplemented
        args = []
        for a in inputs:
            if isinstance(a, Dual):
                args.append(a)
            elif np.ndim(a) == 0 and np.isrealobj(a):
                args.append(float(a))
            else:
                return NotImplemented
        return op(*args)

    def sqrt(self):
        r = math.sqrt(self.v)
        g = 0.5 / r
        return Dual(r, g * self.d1, g * self.d2)

    def exp(self):
        e = math.exp(self.v)
        return Dual(e, e * self.d1, e * self.d2)

    def log(self):
        r = 1.0 / self.v
        return Dual(math.log(self.v), r * self.d1, r * self.d2)


_UFUNCS = {np.add: operator.add, np.subtract: operator.sub, np.multiply: operator.mul,
           np.true_divide: operator.truediv, np.negative: operator.neg, np.positive: operator.pos,
           np.power: operator.pow, np.sqrt: Dual.sqrt, np.exp: Dual.exp, np.log: Dual.log}


# ---------------------------------------------------------------------------------------
# numba: a value type of three float64
# ---------------------------------------------------------------------------------------


class DualType(types.Type):
    def __init__(self):
        super().__init__(name="Dual")


dual_type = DualType()


@typeof_impl.register(Dual)
def _typeof_dual(val, c):
    return dual_type


@register_model(DualType)
class _DualModel(models.StructModel):
    def __init__(self, dmm, fe_type):
        super().__init__(dmm, fe_type, [("v", types.float64), ("d1", types.float64), ("d2", types.float64)])


make_attribute_wrapper(DualType, "v", "v")
make_attribute_wrapper(DualType, "d1", "d1")
make_attribute_wrapper(DualType, "d2", "d2")


@type_callable(Dual)
def _type_dual(context):
    def typer(v, d1, d2):
        if all(isinstance(a, (types.Float, types.Integer)) for a in (v, d1, d2)):
            return dual_type

    return typer


@lower_builtin(Dual, types.Number, types.Number, types.Number)
def _impl_dual(context, builder, sig, args):
    out = cgutils.create_struct_proxy(sig.return_type)(context, builder)
    for name, val, ty in zip(("v", "d1", "d2"), args, sig.args):
        setattr(out, name, context.cast(builder, val, ty, types.float64))
    return out._getvalue()


@unbox(DualType)
def _unbox_dual(typ, obj, c):
    out = cgutils.create_struct_proxy(typ)(c.context, c.builder)
    for name in ("v", "d1", "d2"):
        attr = c.pyapi.object_getattr_string(obj, name)
        num = c.pyapi.number_float(attr)
        setattr(out, name, c.pyapi.float_as_double(num))
        c.pyapi.decref(num)
        c.pyapi.decref(attr)
    is_error = cgutils.is_not_null(c.builder, c.pyapi.err_occurred())
    return NativeValue(out._getvalue(), is_error=is_error)


@box(DualType)
def _box_dual(typ, val, c):
    d = cgutils.create_struct_proxy(typ)(c.context, c.builder, value=val)
    cls = c.pyapi.unserialize(c.pyapi.serialize_object(Dual))
    objs = [c.pyapi.float_from_double(getattr(d, name)) for name in ("v", "d1", "d2")]
    res = c.pyapi.call_function_objargs(cls, objs)
    for o in objs:
        c.pyapi.decref(o)
    c.pyapi.decref(cls)
    return res


def _is_real(t):
    return isinstance(t, (types.Float, types.Integer))


def _isdual(t):
    return isinstance(t, DualType)


@overload(operator.add)
def _add(a, b):
    if _isdual(a) and _isdual(b):
        return lambda a, b: Dual(a.v + b.v, a.d1 + b.d1, a.d2 + b.d2)
    if _isdual(a) and _is_real(b):
        return lambda a, b: Dual(a.v + b, a.d1, a.d2)
    if _is_real(a) and _isdual(b):
        return lambda a, b: Dual(a + b.v, b.d1, b.d2)


@overload(operator.sub)
def _sub(a, b):
    if _isdual(a) and _isdual(b):
        return lambda a, b: Dual(a.v - b.v, a.d1 - b.d1, a.d2 - b.d2)
    if _isdual(a) and _is_real(b):
        return lambda a, b: Dual(a.v - b, a.d1, a.d2)
    if _is_real(a) and _isdual(b):
        return lambda a, b: Dual(a - b.v, -b.d1, -b.d2)


@overload(operator.mul)
def _mul(a, b):
    if _isdual(a) and _isdual(b):
        return lambda a, b: Dual(a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + a.v * b.d2)
    if _isdual(a) and _is_real(b):
        return lambda a, b: Dual(a.v * b, a.d1 * b, a.d2 * b)
    if _is_real(a) and _isdual(b):
        return lambda a, b: Dual(a * b.v, a * b.d1, a * b.d2)


@overload(operator.truediv)
def _div(a, b):
    if _isdual(a) and _isdual(b):
        def impl(a, b):
            r = 1.0 / b.v
            q = a.v * r
            return Dual(q, (a.d1 - q * b.d1) * r, (a.d2 - q * b.d2) * r)
        return impl
    if _isdual(a) and _is_real(b):
        def impl(a, b):
            r = 1.0 / b
            return Dual(a.v * r, a.d1 * r, a.d2 * r)
        return impl
    if _is_real(a) and _isdual(b):
        def impl(a, b):
            r = 1.0 / b.v
            q = a * r
            g = -q * r
            return Dual(q, g * b.d1, g * b.d2)
        return impl


@overload(operator.neg)
def _neg(a):
    if _isdual(a):
        return lambda a: Dual(-a.v, -a.d1, -a.d2)


@overload(operator.pos)
def _pos(a):
    if _isdual(a):
        return lambda a: a


@overload(operator.pow)
def _pow(a, p):
    if _isdual(a) and isinstance(p, types.Integer):
        def impl(a, p):
            vp1 = a.v ** (p - 1)
            g = p * vp1
            return Dual(vp1 * a.v, g * a.d1, g * a.d2)
        return impl
    if _isdual(a) and isinstance(p, types.Float):
        def impl(a, p):
            vp = a.v ** p
            g = p * vp / a.v
            return Dual(vp, g * a.d1, g * a.d2)
        return impl


def _sqrt_impl(a):
    r = math.sqrt(a.v)
    g = 0.5 / r
    return Dual(r, g * a.d1, g * a.d2)


def _exp_impl(a):
    e = math.exp(a.v)
    return Dual(e, e * a.d1, e * a.d2)


def _log_impl(a):
    r = 1.0 / a.v
    return Dual(math.log(a.v), r * a.d1, r * a.d2)


for _fn, _impl in ((np.sqrt, _sqrt_impl), (math.sqrt, _sqrt_impl), (np.exp, _exp_impl), (math.exp, _exp_impl),
                   (np.log, _log_impl), (math.log, _log_impl)):
    def _make(impl):
        def ov(a):
            if _isdual(a):
                return impl
        return ov
    overload(_fn)(_make(_impl))
