"""A composition of components: its layout, its data-flow order and its compiled functions.

:class:`System` takes components (see :mod:`fightersim.simulation.component`), checks that
every input is produced exactly once, orders the continuous components by data flow (a
signal must be computed before it is read; states, held discrete outputs and external
inputs are known at the start of an evaluation), and writes the compiled functions:

* ``evaluate(t, x, held, ext, P, xdot, sig, want_sig)``: the continuous states' rates and,
  with ``want_sig``, every signal;
* ``discrete_update(...)``: the frames of the discrete components that are due, each one
  seeing the frame's measured signals and the new outputs of the discrete components
  before it in data-flow order (a pilot before the flight control system it drives);
* ``step_eval(...)``: the frames due at a time and the evaluation after them;
* ``run(...)``: the fixed-step RK4 executive (see :mod:`.executive`).

``evaluate`` and ``discrete_update`` are entry points from Python (analysis, Python
components) and are inlined into ``step_eval``, the one composition function ``run`` calls:
numba compiles every called function with all its callees' code, so a composition's kernels
are compiled into two functions (``step_eval``, ``run``) rather than into each entry point.

The layout, the one source of names, slots and units, is the bus ``signals``: the
continuous states, then the held discrete outputs, the external inputs (``ext:NAME``),
the constants, then the continuous components' outputs in evaluation order.
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from .codegen import load_module
from ..component import EXTERNAL, Component

__all__ = ["System"]

#: generated modules by composition structure, so a repeated composition skips writing its code
_MODULES: dict = {}


class System:
    """Components composed by their signal names.

    Parameters
    ----------
    components : sequence of Component
        The models; continuous ones are reordered by data flow, discrete ones keep their
        data-flow order too.
    external : sequence of (str, str)
        External inputs (name without the ``ext:`` prefix, unit), sampled at the plant step.
    constants : dict of str -> (float, str)
        Named constant signals (value, unit).
    name : str
        For messages.
    """

    def __init__(self, components, external=(), constants=None, name: str = "system"):
        self.name = name
        comps = list(components)
        names = [c.name for c in comps]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise InputError(f"{name}: component names must be unique; repeated: {', '.join(sorted(dup))}")
        self.external = tuple((n, u) for n, u in external)
        self.constants = dict(constants or {})
        continuous = [c for c in comps if not c.is_discrete]
        discrete = [c for c in comps if c.is_discrete]
        # -- the bus: states, held outputs, external inputs, constants, continuous outputs
        units: dict[str, str] = {}
        producer: dict[str, str] = {}

        def add(sig, unit, who):
            if sig in producer:
                raise InputError(f"{name}: signal {sig!r} is produced by both {producer[sig]!r} and {who!r}")
            producer[sig] = who
            units[sig] = unit

        self.state_names: list[str] = []
        for c in continuous:
            for s, u in c.states:
                add(s, u, c.name)
                self.state_names.append(s)
        for c in discrete:
            for s, u in c.outputs:
                add(s, u, c.name)
        for n, u in self.external:
            add(EXTERNAL + n, u, "external input")
        for n, (v, u) in self.constants.items():
            add(n, u, "constant")
        known = set(producer)
        order, pending = [], list(continuous)
        for c in continuous:
            for s, u in c.outputs:
                add(s, u, c.name)
        while pending:
            ready = [c for c in pending if all(i in known for i in c.inputs)]
            if not ready:
                missing = {i for c in pending for i in c.inputs if i not in producer}
                if missing:
                    c = next(c for c in pending if any(i in missing for i in c.inputs))
                    bad = next(i for i in c.inputs if i in missing)
                    raise InputError(f"{name}: component {c.name!r} reads signal {bad!r}, which nothing "
                                     f"produces; known signals: {', '.join(sorted(producer))}")
                cyc = ", ".join(c.name for c in pending)
                raise InputError(f"{name}: algebraic loop among {cyc}: each needs another's output in the "
                                 "same evaluation (break it with a state or a discrete component)")
            for c in ready:
                order.append(c)
                pending.remove(c)
                known.update(c.output_names)
        for c in discrete:
            for i in c.inputs:
                if i not in producer:
                    raise InputError(f"{name}: component {c.name!r} reads signal {i!r}, which nothing produces; "
                                     f"known signals: {', '.join(sorted(producer))}")
        self.continuous = order
        self.discrete = self._discrete_order(discrete)
        # the discrete layout follows the discrete components' data-flow order
        self.discrete_state_names = [f"{c.name}.{s}" for c in self.discrete for s, _ in c.discrete_states]
        self.held_names = [s for c in self.discrete for s in c.output_names]
        self.held_owner = [k for k, c in enumerate(self.discrete) for _ in c.outputs]
        self.signals = (list(self.state_names) + list(self.held_names) + [EXTERNAL + n for n, _ in self.external]
                        + list(self.constants) + [s for c in order for s in c.output_names])
        self.units = units
        self.index = {s: k for k, s in enumerate(self.signals)}
        self.producer = producer
        # -- parameters: one vector, each component at its offset; the constants after them
        blocks, self.offsets, off = [], {}, 0
        for c in order + self.discrete:
            self.offsets[c.name] = off
            blocks.append(c.params)
            off += c.params.size
        self.constant_offset = off
        blocks.append(np.array([v for v, _ in self.constants.values()], dtype=np.float64))
        # each compiled discrete component's hold (1: its outputs ramp over a frame) is a value,
        # not code: held and interpolated outputs share one compiled composition
        self.hold_offset = off + len(self.constants)
        blocks.append(np.array([float(c.hold == "interpolate") for c in self.discrete if c.python is None],
                               dtype=np.float64))
        self.P = np.ascontiguousarray(np.concatenate(blocks) if blocks else np.zeros(0))
        self.x0 = np.array([dict(c.initial).get(s, 0.0) for c in continuous for s in c.state_names],
                           dtype=np.float64)
        self.xd0 = np.array([dict(c.initial).get(s, 0.0) for c in self.discrete for s, _ in c.discrete_states],
                            dtype=np.float64)
        self.held0 = np.array([dict(c.initial_outputs).get(s, 0.0) for c in self.discrete for s in c.output_names],
                              dtype=np.float64)
        self.compiled_discrete = [c for c in self.discrete if c.python is None]
        self.python_discrete = [c for c in self.discrete if c.python is not None]
        self._module = None

    # -- layout -----------------------------------------------------------------------------
    @property
    def n_states(self) -> int:
        """Number of continuous states."""
        return len(self.state_names)

    @property
    def external_names(self) -> tuple:
        """External input names (without the ``ext:`` prefix)."""
        return tuple(n for n, _ in self.external)

    def component(self, name: str) -> Component:
        """The component with this name."""
        for c in self.continuous + self.discrete:
            if c.name == name:
                return c
        raise InputError(f"{self.name}: no component {name!r}; accepted: "
                         f"{', '.join(c.name for c in self.continuous + self.discrete)}")

    def _discrete_order(self, discrete):
        out, pending = [], list(discrete)
        outputs = {s: c.name for c in discrete for s in c.output_names}
        while pending:
            for c in pending:
                deps = {outputs[i] for i in c.inputs if i in outputs} - {c.name}
                if deps <= {d.name for d in out}:
                    out.append(c)
                    pending.remove(c)
                    break
            else:  # a cycle among discrete components: each sees the other's previous frame
                out.extend(pending)
                break
        return out

    # -- compiled functions -------------------------------------------------------------------
    @property
    def module(self):
        """The generated module (written and compiled on first use, then cached)."""
        if self._module is None:
            key = self.structure()
            if key not in _MODULES:
                _MODULES[key] = load_module(self.source(), self.name)
            self._module = _MODULES[key]
        return self._module

    def structure(self) -> tuple:
        """What the generated code depends on (not the parameter values): a cache key."""
        comps = tuple((c.name, c.kernel, c.source, c.inputs, c.output_names, c.state_names,
                       len(c.discrete_states), c.rate_hz is None, c.python is None, c.params.size, c.feedthrough)
                      for c in self.continuous + self.discrete)
        return comps, tuple(self.state_names), self.external_names, tuple(self.constants)

    def source(self) -> str:
        """The text of the generated module."""
        from .executive import LOOP_TEMPLATE

        lines = ["# generated by fightersim.simulation.system; do not edit", "import math",
                 "import numpy as np", "from fightersim._numba import njit", ""]
        alias = {}
        for j, c in enumerate(self.continuous + self.compiled_discrete):
            a = f"_k{j}"
            alias[c.name] = a
            if c.source is not None:
                if "def kernel(" not in c.source:
                    raise InputError(f"component {c.name!r}: source must define 'def kernel(...)'")
                lines.append(c.source.replace("def kernel(", f"def {a}_py(", 1))
                # numba inlines a call of more than 30 arguments badly (Python compiles it to a
                # *args call, which numba's inliner refuses): such a kernel is a compiled
                # function of its own, which LLVM may still inline
                n_args = 3 + len(c.state_names) + len(c.discrete_states) + len(c.inputs)
                lines.append(f"{a} = njit(inline='always')({a}_py)" if n_args <= 30 else f"{a} = njit({a}_py)")
            else:
                mod, _, fn = c.kernel.partition(":")
                if not fn:
                    raise InputError(f"component {c.name!r}: kernel={c.kernel!r} must be 'module:function'")
                lines.append(f"from {mod} import {fn} as {a}")
        lines.append("")
        v = {s: f"v{k}" for k, s in enumerate(self.signals)}

        def unpack(body, indent, x_arr="x", held_arr="held"):
            for k, s in enumerate(self.state_names):
                body.append(f"{indent}{v[s]} = {x_arr}[{k}]")
            for k, s in enumerate(self.held_names):
                body.append(f"{indent}{v[s]} = {held_arr}[{k}]")
            for k, (n, _) in enumerate(self.external):
                body.append(f"{indent}{v[EXTERNAL + n]} = ext[{k}]")
            for k, n in enumerate(self.constants):
                body.append(f"{indent}{v[n]} = P[{self.constant_offset + k}]")

        state_slot = {s: k for k, s in enumerate(self.state_names)}

        def call(c, indent, rates=True):
            res = [v[s] for s in c.output_names] + [f"d{state_slot[s]}" for s in c.state_names]
            # np.intp: a plain integer literal would compile the kernel once per offset (numba
            # specializes on literal arguments); inlined, the offset folds to a constant anyway
            args = ["t", "P", f"np.intp({self.offsets[c.name]})"] + [v[s] for s in c.state_names] + [v[i] for i in c.inputs]
            lhs = ", ".join(res) if len(res) > 1 else (res[0] if res else "_")
            return f"{indent}{lhs} = {alias[c.name]}({', '.join(args)})"

        # evaluate
        body = ['@njit(inline="always")', "def evaluate(t, x, held, ext, P, xdot, sig, want_sig):"]
        unpack(body, "    ")
        for c in self.continuous:
            body.append(call(c, "    "))
        body += self._results_code(v)
        lines += body + [""]
        # discrete update: the continuous signals the due components read, then each frame
        body = ['@njit(inline="always")', "def discrete_update(t, x, xd, held, prev, eff, ext, P, due):"]
        unpack(body, "    ", held_arr="eff")
        needed = set()
        for c in self.compiled_discrete:
            needed.update(c.inputs)
        needed_comps = set()
        for c in reversed(self.continuous):
            if needed & set(c.output_names):
                needed_comps.add(c.name)
                needed.update(c.inputs)
        for c in self.continuous:
            if c.name in needed_comps:
                body.append(call(c, "    "))  # its rates land in unused locals
        body += self._frames_code(v, alias, "    ")
        body.append("    return")
        lines += body + [""]
        lines += self._step_eval_code(v, alias, unpack, call)
        lines.append(LOOP_TEMPLATE)
        return "\n".join(lines) + "\n"

    def _frames_code(self, v, alias, indent) -> list:
        """The due frames, each seeing the new outputs of the discrete components before it."""
        body, xd_off, held_off = [], 0, 0
        for c in self.discrete:
            n_o, n_d = len(c.outputs), len(c.discrete_states)
            if c.python is None:
                k = self.compiled_discrete.index(c)
                body.append(f"{indent}if due[{k}]:")
                res = [f"o{held_off + m}" for m in range(n_o)] + [f"xd[{xd_off + m}]" for m in range(n_d)]
                args = (["t", "P", f"np.intp({self.offsets[c.name]})"] + [f"xd[{xd_off + m}]" for m in range(n_d)]
                        + [v[i] for i in c.inputs])
                lhs = ", ".join(res) if len(res) > 1 else (res[0] if res else "_")
                body.append(f"{indent}    {lhs} = {alias[c.name]}({', '.join(args)})")
                for m in range(n_o):
                    j = held_off + m
                    body.append(f"{indent}    prev[{j}] = eff[{j}]")
                    body.append(f"{indent}    held[{j}] = o{j}")
                    body.append(f"{indent}    {v[c.output_names[m]]} = o{j}")
                    # held at once; an interpolated output starts its ramp at prev
                    body.append(f"{indent}    if P[{self.hold_offset + k}] == 0.0:")
                    body.append(f"{indent}        eff[{j}] = o{j}")
            xd_off += n_d
            held_off += n_o
        return body or [f"{indent}pass"]

    def _step_eval_code(self, v, alias, unpack, call) -> list:
        """``step_eval``: the frames due at t and the evaluation after them.

        When the discrete components read only signals that do not depend on their own held
        outputs (states, air data, load factors through the actuators' states: a component
        without feedthrough breaks the dependence), the frames run inside the one evaluation,
        as JSBSim runs its FCS inside its frame: the evaluation as the frames find it, the
        frames, then again the components that read what the frames changed.  Otherwise the
        frames run first, on an evaluation of their own.
        """
        held = set(self.held_names)
        dependent = set(held)
        after = []  # read a held output: run again after the frames (their rates, or outputs too)
        for c in self.continuous:
            if dependent & set(c.inputs):
                after.append(c)
                if c.feedthrough:
                    dependent.update(c.output_names)
        reads = {i for c in self.compiled_discrete for i in c.inputs}
        head = ["@njit", "def step_eval(t, x, xd, held, prev, eff, ext, P, due, do_frames, xdot, sig, want_sig):"]
        if not self.compiled_discrete:  # no frames: the evaluation itself (inlined, not a second copy)
            return head + ["    evaluate(t, x, eff, ext, P, xdot, sig, want_sig)", ""]
        if reads & (dependent - held):
            return head + ["    if do_frames:", "        discrete_update(t, x, xd, held, prev, eff, ext, P, due)",
                           "    evaluate(t, x, eff, ext, P, xdot, sig, want_sig)", ""]
        # what the frames read, with everything its kernels take as arguments
        first, need = set(), set(reads)
        for c in reversed(self.continuous):
            if need & set(c.output_names):
                first.add(c.name)
                need.update(c.inputs)
        body = list(head)
        unpack(body, "    ", held_arr="eff")
        for c in self.continuous:  # the signals as the frames find them
            if c.name in first:
                body.append(call(c, "    "))
        body.append("    if do_frames:")
        body += self._frames_code(v, alias, "        ")
        # the continuous part sees the effective outputs: an interpolated one's ramp start (a
        # held one's eff is its new output already)
        body += [f"        {v[s]} = eff[{j}]" for j, s in enumerate(self.held_names)]
        redo = [c for c in self.continuous if c.name in first and c in after]
        if redo:  # their rates follow what the frames changed
            body.append("    if do_frames:")
            body += [call(c, "        ") for c in redo]
        for c in self.continuous:
            if c.name not in first:
                body.append(call(c, "    "))
        return body + self._results_code(v) + [""]

    def _results_code(self, v) -> list:
        """The rates into ``xdot``, and with ``want_sig`` every signal into ``sig``."""
        body = [f"    xdot[{k}] = d{k}" for k in range(self.n_states)] + ["    if want_sig:"]
        body += [f"        sig[{k}] = {v[s]}" for k, s in enumerate(self.signals)] or ["        pass"]
        return body

    # -- evaluation from Python --------------------------------------------------------------
    def evaluate(self, x, ext=None, t: float = 0.0, held=None):
        """Rates and signals at a state (Python entry to the compiled evaluation).

        Parameters
        ----------
        x : ndarray (n_states,)
            Continuous states in layout order.
        ext : ndarray, optional
            External inputs in ``external`` order (0 when omitted).
        t : float
            Time (s).
        held : ndarray, optional
            Held discrete outputs (their initial outputs when omitted).

        Returns
        -------
        xdot : ndarray (n_states,)
        sig : ndarray (len(signals),)
            Every signal, in ``signals`` order.
        """
        xdot = np.empty(self.n_states)
        sig = np.empty(len(self.signals))
        e = np.zeros(len(self.external)) if ext is None else np.ascontiguousarray(ext, dtype=np.float64)
        h = self.held0 if held is None else np.ascontiguousarray(held, dtype=np.float64)
        self.module.evaluate(float(t), np.ascontiguousarray(x, dtype=np.float64), h, e, self.P, xdot, sig, True)
        return xdot, sig

    def __repr__(self) -> str:
        return (f"System({self.name!r}: {len(self.continuous)} continuous, {len(self.discrete)} discrete "
                f"components, {self.n_states} states, {len(self.signals)} signals)")
