"""Train the Smoothed Sarsa policy's weights headless (thesis 6.2, 7.5): ``./errand train policy``.

Episodes run over seeded generated scenarios (n tasks drawn from ``sizes``) in the default
office, twin_corridor and generated offices, on ``workers`` processes, in rounds: every worker
runs one episode from the current weights, learning as it goes, and the round's weights are the
mean of the workers' (parameter averaging). Each episode's office, scenario and seeds are a pure
function of (``seed``, episode index), so a run is deterministic for a seed and a worker count.
Every ``eval_every`` episodes the greedy policy (no exploration, no learning) is evaluated on
fixed scenarios, with the manual policy's figure on the same scenarios beside it. The run
directory holds a checkpoint after every round (``--resume`` goes on from it), ``curve.json``
and ``curve.png``; the weights go to ``config/policy/NAME.yaml``.

Read top to bottom: the settings, what one episode is, the training loop, the command line.
"""

from __future__ import annotations

import json
import os
import sys
import time
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path

import numpy as np
from errand.policy.sarsa import SarsaConfig
from errand.policy.spec import PolicySpec, RewardSpec
from errand.policy.weights import full_weights

from .episode import (
    GENERATED,
    GENERATED_KINDS,
    ROOT,
    SHIPPED_OFFICES,
    make_episode,
    office_exists,
    run_spec,
)
from .fanout import FanOut, FanOutError, add_ray_argument
from .stats import mean_ci95

#: The offices training draws from; ``generated`` is a new generated office per episode.
OFFICES = (*SHIPPED_OFFICES, GENERATED)
#: The evaluation scenarios' sizes.
EVAL_SIZES = (2, 4, 6)
#: The tracker updates every 0.5 s (the graph's 2 Hz observations).
UPDATE_PERIOD_S = 0.5


def parse_sizes(text: str) -> tuple[int, ...]:
    """``1-10`` or ``2,4`` -> the task counts."""
    if "-" in text:
        lo, hi = (int(x) for x in text.split("-"))
        return tuple(range(lo, hi + 1))
    return tuple(int(x) for x in text.split(","))


def _opt(default, help: str, **kw):
    return field(default=default, metadata={"help": help, **kw})


@dataclass(frozen=True)
class TrainSettings:
    """Everything a training run's result depends on (a checkpoint resumes only with the same
    settings, ``episodes`` aside). Each field is a ``--option`` of ``./errand train policy``."""

    episodes: int = _opt(4000, "training episodes in all")
    workers: int = _opt(2, "worker processes (episodes per parameter-averaging round)")
    seed: int = _opt(0, "seed of the episodes' offices, scenarios and draws")
    smoothing: str = _opt(
        "k",
        "k: backups delayed k decisions (Algorithm 3); mu: mu-smoothing with variability "
        "traces (Algorithm 4)",
        choices=("k", "mu"),
    )
    k: int = _opt(2, "backup delay, decisions (0 = plain Sarsa)")
    mu: float = _opt(0.9, "smoothing mu: the traces' decay")
    alpha: float = _opt(0.05, "step size (normalised LMS)")
    gamma: float = _opt(0.995, "discount per sim second")
    state_mode: str = _opt(
        "most_likely", "the smoothed state backed up on", choices=("most_likely", "belief")
    )
    q_form: str = _opt(
        "raw",
        "how Q reads the features: raw (w . phi) or centred (a state-value part over the mean "
        "of the decision's candidates plus a part centred over them, which alone ranks; "
        "raw --init weights are converted, deciding as they did)",
        choices=("raw", "centred"),
    )
    epsilon: float = _opt(0.3, "exploration probability at the start")
    epsilon_min: float = _opt(0.02, "exploration probability after the decay")
    epsilon_episodes: int = _opt(2000, "episodes over which epsilon decays linearly")
    particles: int = _opt(300, "tracker particles per entity")
    lag_s: float = _opt(120.0, "tracker smoothing lag, sim seconds (covers k decisions)")
    time_limit_s: float = _opt(1800.0, "an episode stops after this many sim seconds")
    offices: tuple[str, ...] = _opt(
        OFFICES, "offices to draw from, comma-separated (generated: a new one per episode)",
        parse=lambda s: tuple(s.split(",")),
    )  # fmt: skip
    sizes: tuple[int, ...] = _opt(
        tuple(range(1, 11)), "task counts to draw from: 1-10 or 2,4", parse=parse_sizes
    )
    eval_every: int = _opt(200, "evaluate the greedy policy every this many episodes")
    eval_seeds: int = _opt(10, "evaluation scenarios per size (sizes 2, 4, 6)")
    keep: str = _opt(
        "last",
        "the weights written: last (the run's end) or best (the evaluation with the lowest mean "
        "total completion time, the starting weights included; the evaluation scenarios then "
        "choose them, so judge them on others: bench/learned_policy.py, or --office's held-back "
        "report)",
        choices=("last", "best"),
    )
    shaped_reward: str = _opt("", "a trained reward file (config/rewards/*.yaml) to add")
    shaped_scale: float = _opt(10.0, "the shaped reward times this")
    fail_cost: float = _opt(
        0.0,
        "each failed or timed-out pick-up or delivery costs the learner this much more (sim s, "
        "the reward's unit; training only: the weights decide as they would); 0 = none",
    )

    def __post_init__(self):
        self.sarsa_config()  # the learner's own checks (k, mu, alpha, gamma, state_mode)
        for name in ("episodes", "workers", "eval_every", "eval_seeds", "particles"):
            if getattr(self, name) < 1:
                raise ValueError(f"--{name.replace('_', '-')} must be >= 1")
        if not (np.isfinite(self.fail_cost) and self.fail_cost >= 0.0):
            raise ValueError(f"--fail-cost {self.fail_cost}: must be finite and >= 0")
        if self.keep not in ("last", "best"):
            raise ValueError(f"--keep {self.keep!r}: expected last or best")
        unknown = [o for o in self.offices if not office_exists(o)]
        if unknown:
            raise ValueError(f"--offices: no office {unknown[0]!r} (config/offices/NAME.yaml, "
                             f"a file, or {' or '.join(GENERATED_KINDS)})")  # fmt: skip

    def sarsa_config(self) -> SarsaConfig:
        return SarsaConfig(k=self.k, alpha=self.alpha, gamma=self.gamma,
                           state_mode=self.state_mode, smoothing=self.smoothing,
                           mu=self.mu, q_form=self.q_form)  # fmt: skip

    def reward_spec(self) -> RewardSpec:
        """The learner's reward: the task's (priorities, time), less ``fail_cost`` for each
        failed or timed-out act, plus the shaped reward of ``shaped_reward`` (times
        ``shaped_scale``) over the abstract states."""
        return RewardSpec(file=self.shaped_reward, scale=self.shaped_scale,
                          fail_cost=self.fail_cost)  # fmt: skip

    def policy_spec(self, weights=None, epsilon: float = 0.0, learning: bool = False):
        """The learned policy of ``weights`` in these settings (None: the manual policy), with
        the learner's reward."""
        if weights is None:
            return PolicySpec("manual", reward=self.reward_spec())
        return PolicySpec("sarsa", weights=tuple(weights), sarsa=self.sarsa_config(),
                          epsilon=epsilon, learning=learning,
                          reward=self.reward_spec())  # fmt: skip

    @property
    def lag_updates(self) -> int:
        return int(np.ceil(self.lag_s / UPDATE_PERIOD_S))

    def epsilon_at(self, episode: int) -> float:
        frac = min(1.0, episode / max(1, self.epsilon_episodes))
        return float(self.epsilon + (self.epsilon_min - self.epsilon) * frac)

    def resumable(self) -> dict:
        """The settings a checkpoint must match (JSON types): all but the episode count and which
        weights are written."""
        d = json.loads(json.dumps(asdict(self)))
        d.pop("episodes")
        d.pop("keep")  # which weights are written, not how they are trained
        return d


def settings_from(d: dict) -> TrainSettings:
    """The settings of a checkpoint or a ``curve.json``, also one written before ``lag_s``,
    ``smoothing`` and ``mu`` were settings (they take their defaults, ``lag_updates`` its
    seconds)."""
    d = dict(d)
    if "lag_updates" in d and "lag_s" not in d:
        d["lag_s"] = d["lag_updates"] * UPDATE_PERIOD_S
    kw = {f.name: d[f.name] for f in fields(TrainSettings) if f.name in d}
    for name in ("offices", "sizes"):
        if name in kw:
            kw[name] = tuple(kw[name])
    return TrainSettings(**kw)


# ---------------------------------------------------------------- one episode
@dataclass(frozen=True)
class EpisodeSpec:
    """The office, size and seeds of one episode."""

    office: str
    gen_seed: int
    n: int
    scenario_seed: int
    episode_seed: int


def training_spec(seed: int, index: int, offices, sizes) -> EpisodeSpec:
    """Training episode ``index`` of a run of ``seed`` (a pure function of both)."""
    rng = np.random.default_rng([seed, index, 77])
    office = str(offices[int(rng.integers(len(offices)))])
    return EpisodeSpec(
        office=office,
        gen_seed=int(rng.integers(1_000_000)) if office in GENERATED_KINDS else 0,
        n=int(sizes[int(rng.integers(len(sizes)))]),
        scenario_seed=int(rng.integers(1_000_000)),
        episode_seed=int(rng.integers(2**31)),
    )


def evaluation_offices(offices) -> tuple[str, ...]:
    """The offices the evaluation scenarios are in: the named (not generated) offices trained
    on, or the shipped ones when only generated offices are."""
    return tuple(o for o in offices if o not in GENERATED_KINDS) or SHIPPED_OFFICES


def evaluation_specs(n_seeds: int, offices=SHIPPED_OFFICES) -> list[EpisodeSpec]:
    """The fixed evaluation scenarios: ``n_seeds`` per size of EVAL_SIZES, in ``offices`` in
    turn (by default the default office and twin_corridor alternately)."""
    return [
        EpisodeSpec(offices[i % len(offices)], 0, n, 900_000 + i, 800_000 + 10 * i + n)
        for i in range(n_seeds)
        for n in EVAL_SIZES
    ]


def held_back_specs(office: str, n_seeds: int) -> list[EpisodeSpec]:
    """Scenarios of ``office`` that training never runs and its evaluation never reads:
    training draws scenario seeds below 1,000,000 and the evaluation's are 900,000 + i; these
    are 2,000,000 + i. ``n_seeds`` per size of EVAL_SIZES."""
    return [
        EpisodeSpec(office, 0, n, 2_000_000 + i, 3_000_000 + 10 * i + n)
        for i in range(n_seeds)
        for n in EVAL_SIZES
    ]


@dataclass(frozen=True)
class EpisodeJob:
    """One episode for a worker: what it runs (``episode``), with which policy, and how."""

    episode: EpisodeSpec
    settings: TrainSettings
    policy: PolicySpec


def run_job(job: EpisodeJob) -> dict:
    """One episode of ``job``: its figures, and the weights it ends with when it learned."""
    s, where = job.settings, job.episode
    episode = make_episode(where.office, seed=where.scenario_seed, n_tasks=where.n,
                           gen_seed=where.gen_seed)  # fmt: skip
    rng = np.random.default_rng(where.episode_seed)
    learned = job.policy.kind != "manual"
    out = run_spec(episode, job.policy, rng=rng, policy_rng=rng.spawn(1)[0] if learned else None,
                   particles=s.particles, lag_updates=s.lag_updates,
                   time_limit_s=s.time_limit_s)  # fmt: skip
    policy = out.policy
    return {
        "weights": policy.weights.tolist() if learned else None,
        "total_s": out.total_s,
        "finished": out.finished,
        "return": out.result.total_reward,
        "decisions": len(out.result.decisions),
        "wall_s": out.wall_s,
        "td": float(np.mean(np.abs(policy.learner.td_errors))) if job.policy.learning else None,
    }


def evaluate(fan: FanOut, policy: PolicySpec, settings: TrainSettings, specs) -> dict:
    """The greedy ``policy`` on ``specs``."""
    rows = fan.map(run_job, [EpisodeJob(s, settings, policy) for s in specs])
    return {
        "mean_total_s": float(np.mean([r["total_s"] for r in rows])),
        "unfinished": int(sum(not r["finished"] for r in rows)),
        "episodes": len(rows),
        "totals_s": [r["total_s"] for r in rows],  # per evaluation scenario, in order
    }


# ---------------------------------------------------------------- the training loop
@dataclass
class Checkpoint:
    """A run's state after a round: written to RUN_DIR/checkpoint.json (atomically)."""

    settings: dict
    episode: int
    weights: list
    curve: list
    manual: dict | None = None
    wall_s: float = 0.0
    #: The last run stopped before ``settings.episodes`` for its wall budget.
    stopped_early: bool = False

    def save(self, path: Path) -> None:
        tmp = path.with_suffix(".tmp")
        tmp.write_text(json.dumps(asdict(self)))
        os.replace(tmp, path)


@dataclass(frozen=True)
class Budget:
    """A wall-clock budget for a whole command: training stops before a round that would leave
    too little time for what must follow it (the final evaluation, and ``after_episodes`` more
    episodes: an ``--office`` report), each priced at the evaluations' measured seconds an
    episode. ``started`` is the command's ``time.perf_counter()`` at its start."""

    seconds: float
    started: float
    after_episodes: int = 0
    #: Kept back for what the estimate does not see (the report's worker start, its episodes
    #: being longer than the evaluation's): a 15-minute run with none took 15.1 minutes.
    margin: float = 0.05

    def allows(self, round_s: float, eval_s_per_episode: float, eval_episodes: int) -> bool:
        tail = eval_s_per_episode * (eval_episodes + self.after_episodes)
        spent = time.perf_counter() - self.started
        return spent + round_s + tail <= (1.0 - self.margin) * self.seconds


def train(settings: TrainSettings, run_dir: Path, init_weights: np.ndarray,
          resume: bool = False, log=print, ray: str | None = None,
          budget: Budget | None = None) -> Checkpoint:  # fmt: skip
    """Train from ``init_weights`` (or the run directory's checkpoint, ``resume``) until
    ``settings.episodes`` (or, with a ``budget``, until a round more would overrun it: then the
    state ends with an evaluation and ``stopped_early``); returns the final state.
    ``ValueError`` when the checkpoint was written with other settings. ``ray`` (None: local
    processes) is :class:`FanOut`'s: the same settings train the same weights on either."""
    from tqdm import tqdm

    run_dir.mkdir(parents=True, exist_ok=True)
    path = run_dir / "checkpoint.json"
    if resume and path.exists():
        state = Checkpoint(**json.loads(path.read_text()))
        state.weights = list(map(float, full_weights(state.weights)))  # one of 14 features
        # read through settings_from: a checkpoint written before lag_s and mu were settings
        if settings_from(state.settings).resumable() != settings.resumable():
            raise ValueError(f"{path} was written with {state.settings}; run without --resume "
                             "to start over")  # fmt: skip
        log(f"resuming {path} at episode {state.episode}")
        state.stopped_early = False
    else:
        state = Checkpoint(settings.resumable(), 0, list(map(float, init_weights)), [])
    specs = evaluation_specs(settings.eval_seeds, evaluation_offices(settings.offices))
    t_start = time.perf_counter() - state.wall_s
    if state.manual is not None and state.curve and state.episode >= settings.episodes:
        return state  # a finished run, resumed: nothing to run
    eval_s: list[float] = []  # wall seconds an evaluation episode, as measured
    round_s: list[float] = []

    def evaluated(weights) -> dict:
        t0 = time.perf_counter()
        out = evaluate(fan, settings.policy_spec(weights), settings, specs)
        eval_s.append((time.perf_counter() - t0) / len(specs))
        return out

    with FanOut(settings.workers, ray=ray) as fan:
        if state.manual is None:
            state.manual = evaluated(None)
        if not state.curve:
            state.curve.append({"episode": 0, "wall_s": 0.0, "weights": list(state.weights),
                                **evaluated(state.weights)})  # fmt: skip
        bar = tqdm(total=settings.episodes, initial=state.episode, unit="ep", dynamic_ncols=True,
                   disable=None)  # fmt: skip
        recent: list[float] = []

        def evaluate_now() -> None:
            state.curve.append({"episode": state.episode, "wall_s": time.perf_counter() - t_start,
                                "weights": list(state.weights),
                                **evaluated(state.weights)})  # fmt: skip
            c = state.curve[-1]
            log(f"evaluation at {c['episode']}: {c['mean_total_s']:.1f} s mean total "
                f"(manual {state.manual['mean_total_s']:.1f} s), "
                f"{c['unfinished']} unfinished")  # fmt: skip

        while state.episode < settings.episodes:
            if budget is not None and not budget.allows(
                np.mean(round_s[-5:]) if round_s else 0.0,
                np.mean(eval_s) if eval_s else 0.0, len(specs)
            ):  # fmt: skip
                state.stopped_early = True
                log(f"stopping at episode {state.episode} of {settings.episodes}: another round "
                    f"would overrun the {budget.seconds / 60:g}-minute budget")  # fmt: skip
                break
            t_round = time.perf_counter()
            # One round: every worker learns from the same weights; their mean goes on.
            e0 = state.episode
            n = min(settings.workers, settings.episodes - e0)
            jobs = [
                EpisodeJob(training_spec(settings.seed, e0 + i, settings.offices, settings.sizes),
                           settings, settings.policy_spec(state.weights,
                                                          settings.epsilon_at(e0 + i), True))
                for i in range(n)
            ]  # fmt: skip
            rows = fan.map(run_job, jobs)
            round_s.append(time.perf_counter() - t_round)
            state.weights = np.mean([r["weights"] for r in rows], axis=0).tolist()
            state.episode = e0 + n
            recent = (recent + [r["total_s"] for r in rows])[-50:]
            bar.update(n)
            bar.set_postfix(recent_total_s=f"{np.mean(recent):.0f}",
                            eps=f"{settings.epsilon_at(e0):.2f}")  # fmt: skip
            if bar.disable and state.episode // 50 > e0 // 50:  # no terminal: a line now and then
                elapsed = time.perf_counter() - t_start
                eps = settings.epsilon_at(e0)
                log(f"  {state.episode}/{settings.episodes} episodes, {elapsed:.0f} s, recent "
                    f"total {np.mean(recent):.0f} s, epsilon {eps:.2f}")  # fmt: skip
            # Evaluate the greedy policy every eval_every episodes, and at the end.
            every = settings.eval_every
            if state.episode // every > e0 // every or state.episode == settings.episodes:
                evaluate_now()
            state.wall_s = time.perf_counter() - t_start
            state.save(path)
        if state.stopped_early and state.curve[-1]["episode"] != state.episode:
            evaluate_now()  # the weights it stopped with, evaluated like the rest
            state.wall_s = time.perf_counter() - t_start
            state.save(path)
        bar.close()
    return state


def kept_evaluation(state: Checkpoint, keep: str) -> dict:
    """The evaluation whose weights a run writes: the last, or the best (lowest mean total
    completion time; the earliest of equals)."""
    if keep == "last":
        return {**state.curve[-1], "weights": list(state.weights)}
    return min(state.curve, key=lambda c: (c["mean_total_s"], c["episode"]))


def write_curve(run_dir: Path, state: Checkpoint) -> None:
    """RUN_DIR/curve.json and curve.png: the greedy evaluations against the manual policy."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    (run_dir / "curve.json").write_text(
        json.dumps({"settings": state.settings, "curve": state.curve,
                    "manual": state.manual, "wall_s": state.wall_s}, indent=1)
    )  # fmt: skip
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot([c["episode"] for c in state.curve], [c["mean_total_s"] for c in state.curve],
            marker="o", ms=3, label="Smoothed Sarsa, greedy")  # fmt: skip
    ax.axhline(state.manual["mean_total_s"], color="k", ls="--", label="manual")
    ax.set(xlabel="training episodes", ylabel="mean total completion time, s",
           title="evaluation scenarios (n = 2, 4, 6)")  # fmt: skip
    ax.legend()
    fig.tight_layout()
    fig.savefig(run_dir / "curve.png", dpi=80)
    plt.close(fig)


# ---------------------------------------------------------------- your own office
#: ``--office FILE``: the settings that differ, unless given (a run that fits in 15 minutes on
#: two cores for an office the size of the shipped ones; docs/policy.md, "Your own office").
OFFICE_PRESET = {"episodes": 400, "eval_every": 100, "epsilon_episodes": 300, "keep": "best"}
#: ``--office``'s wall budget, minutes (training, its evaluations and the report together).
OFFICE_MINUTES = 15.0
#: What an ``--office`` run starts from, and is reported against.
SHIPPED_WEIGHTS = ROOT / "config" / "policy" / "learned.yaml"


def held_back_report(
    settings: TrainSettings, office: str, arms: dict, n_seeds: int, ray: str | None = None
) -> dict:
    """Each arm (name -> its PolicySpec; "manual" among them) on the held-back scenarios of
    ``office`` (:func:`held_back_specs`): mean total completion time [95 %] and each learned
    arm's paired difference from manual (manual - arm: > 0 is faster than manual)."""
    specs = held_back_specs(office, n_seeds)
    with FanOut(settings.workers, ray=ray) as fan:
        totals = {name: evaluate(fan, arm, settings, specs)["totals_s"]
                  for name, arm in arms.items()}  # fmt: skip
    man = np.array(totals["manual"])
    out = {"office": office, "scenarios": len(specs), "sizes": list(EVAL_SIZES), "arms": {}}
    for name, t in totals.items():
        row = {"total_s": mean_ci95(t)}
        if name != "manual":
            row["manual_minus_s"] = mean_ci95(man - np.array(t))
            row["faster_than_manual_pct"] = 100.0 * row["manual_minus_s"]["mean"] / man.mean()
        out["arms"][name] = row
    return out


def format_report(rep: dict) -> str:
    def ci(st):
        lo, hi = st["ci95"]
        return f"{st['mean']:.1f}" + (f" [{lo:.1f}, {hi:.1f}]" if lo is not None else "")

    sizes = ", ".join(map(str, rep["sizes"]))
    lines = [f"held-back scenarios of {rep['office']} ({rep['scenarios']}: n = {sizes}), "
             "total completion time, s [95 %]:"]  # fmt: skip
    for name, row in rep["arms"].items():
        line = f"  {name:>8}: {ci(row['total_s'])}"
        if "manual_minus_s" in row:
            line += (f"; manual - {name}, paired: {ci(row['manual_minus_s'])} "
                     f"({row['faster_than_manual_pct']:+.1f} %)")  # fmt: skip
        lines.append(line)
    return "\n".join(lines)


# ---------------------------------------------------------------- the command line
def add_parser(train_sub, formatter) -> None:
    """``policy`` under ``./errand train``: one option per TrainSettings field, and the run's."""
    p = train_sub.add_parser(
        "policy", help="Smoothed Sarsa weights (config/policy/NAME.yaml)",
        description=__doc__.split("\n\n")[0], formatter_class=formatter,
    )  # fmt: skip
    for f in fields(TrainSettings):
        meta, flag = f.metadata, "--" + f.name.replace("_", "-")
        if "parse" in meta:  # a tuple: its default as it is written on the command line
            shown = ",".join(map(str, f.default))
            if f.name == "sizes":
                shown = f"{f.default[0]}-{f.default[-1]}"
            p.add_argument(flag, type=meta["parse"], default=shown, help=meta["help"])
        elif f.name in OFFICE_PRESET:  # None: the field's default, or --office's
            p.add_argument(flag, type=type(f.default), default=None, choices=meta.get("choices"),
                           help=f"{meta['help']} (default: {f.default}; with --office "
                                f"{OFFICE_PRESET[f.name]})")  # fmt: skip
        else:
            p.add_argument(flag, type=type(f.default), default=f.default, help=meta["help"],
                           choices=meta.get("choices"))  # fmt: skip
    p.add_argument("--office", metavar="FILE",
                   help="train for this office file alone, from the shipped weights (unless "
                        "--init), in about 15 minutes on two cores, and report the result "
                        "against the manual policy and the shipped weights on its held-back "
                        "scenarios; the weights go to config/policy/STEM.yaml")  # fmt: skip
    p.add_argument("--minutes", type=float, default=None,
                   help="wall budget of the whole command: training stops before a round that "
                        "would leave too little time for the final evaluation (and the --office "
                        "report); 0 = none (default: 15 with --office, else none)")  # fmt: skip
    p.add_argument("--held-back", type=int, default=10,
                   help="--office: held-back scenarios per size (n = 2, 4, 6)")  # fmt: skip
    p.add_argument("--name", help="the weights' name: config/policy/NAME.yaml (default: learned; "
                                  "with --office, the file's stem)")  # fmt: skip
    p.add_argument("--out", help="the weights file (default: config/policy/NAME.yaml)")
    p.add_argument("--run-dir", help="checkpoint and curve (default: runs/train-NAME)")
    p.add_argument("--resume", action="store_true", help="go on from the run dir's checkpoint")
    add_ray_argument(p)
    p.add_argument("--init", help="start from these weights (a weights file; default: zeros, "
                                  "with --office the shipped weights)")  # fmt: skip
    p.set_defaults(fn=cmd_train_policy)


def _office_file(path: str) -> str:
    """The office file of ``--office``, checked to load; ValueError with the reason."""
    from .episode import load_office_named

    f = Path(path).expanduser().resolve()
    if f.suffix not in (".yaml", ".yml"):
        raise ValueError(f"--office {path}: expected an office file (.yaml)")
    if not f.is_file():
        raise ValueError(f"--office {path}: no such file")
    try:
        office = load_office_named(str(f))
        if not office.people or not office.objects:
            raise ValueError("it has no people or no objects to deliver")
    except Exception as exc:  # the parser names the file and key
        raise ValueError(f"--office {path}: {exc}") from None
    return str(f)


def cmd_train_policy(a) -> int:
    import psutil
    from errand.mdp import MDPError
    from errand.policy.features import to_centred
    from errand.policy.sarsa import zero_weights
    from errand.policy.weights import WeightsError, load_weights, q_form_of, save_weights

    # the budget counts from the process's start (the imports before this are the user's wait too)
    started = time.perf_counter() - max(0.0, time.time() - psutil.Process().create_time())
    try:
        given = {f.name: getattr(a, f.name) for f in fields(TrainSettings)}
        defaults = TrainSettings.__dataclass_fields__
        for name, value in OFFICE_PRESET.items():
            if given[name] is None:
                given[name] = value if a.office else defaults[name].default
        office = _office_file(a.office) if a.office else None
        if office:
            if tuple(given["offices"]) != OFFICES:
                raise ValueError("--office trains for that office alone: leave out --offices")
            given["offices"] = (office,)
            if a.held_back < 1:
                raise ValueError("--held-back must be >= 1")
        settings = TrainSettings(**given)
        if settings.shaped_reward:
            try:
                settings.reward_spec().build()
            except (MDPError, OSError) as exc:
                raise ValueError(f"--shaped-reward: {exc}") from None
        init_file = a.init or (str(SHIPPED_WEIGHTS) if office else None)
        init = load_weights(init_file)[0] if init_file else zero_weights()
        if q_form_of(init) != settings.q_form:
            if settings.q_form == "raw":
                raise ValueError(f"--init {init_file} is centred-form weights: train it with "
                                 "--q-form centred")  # fmt: skip
            init = to_centred(init)  # the same Q, so the same decisions, to start from
        name = a.name or (Path(office).stem if office else "learned")
        if office and not a.name and name == Path(SHIPPED_WEIGHTS).stem:
            name += "_office"  # never over the shipped weights
        run_dir = Path(a.run_dir or ROOT / "runs" / f"train-{name}")
        minutes = a.minutes if a.minutes is not None else (OFFICE_MINUTES if office else 0.0)
        if minutes < 0:
            raise ValueError(f"--minutes={minutes:g} must be >= 0 (0: no budget)")
        after = 3 * a.held_back * len(EVAL_SIZES) if office else 0  # the report's episodes
        budget = Budget(60.0 * minutes, started, after) if minutes else None
        state = train(settings, run_dir, init, a.resume, ray=a.ray, budget=budget)
    except (ValueError, WeightsError, FanOutError) as exc:
        print(f"errand train policy: {exc}", file=sys.stderr)
        return 2
    out = Path(a.out or ROOT / "config" / "policy" / f"{name}.yaml")
    kept = kept_evaluation(state, settings.keep)
    trained = {
        "episodes": state.episode,
        "wall_s": round(state.wall_s, 1),
        **({"budget_minutes": minutes, "stopped_early": state.stopped_early} if budget else {}),
        "final_eval_total_s": state.curve[-1]["mean_total_s"],
        "manual_eval_total_s": state.manual["mean_total_s"],
        "keep": settings.keep,
        "kept_episode": kept["episode"],
        "kept_eval_total_s": kept["mean_total_s"],
        **{k: v for k, v in state.settings.items() if k not in ("offices", "sizes")},
        "offices": list(settings.offices),
        "sizes": list(settings.sizes),
    }
    if init_file:
        trained["init"] = str(init_file)
    report = None
    if office:
        shipped_w, shipped_t = load_weights(SHIPPED_WEIGHTS)
        shipped = replace(settings, state_mode=shipped_t.get("state_mode") or "most_likely",
                          q_form=shipped_t["q_form"])  # fmt: skip
        arms = {"manual": settings.policy_spec(None), "shipped": shipped.policy_spec(shipped_w),
                "trained": settings.policy_spec(kept["weights"])}  # fmt: skip
        report = held_back_report(settings, office, arms, a.held_back, ray=a.ray)
        (run_dir / "report.json").write_text(json.dumps(report, indent=1))
        trained["held_back"] = {k: round(v["total_s"]["mean"], 1)
                                for k, v in report["arms"].items()}  # fmt: skip
    save_weights(out, kept["weights"], trained)
    write_curve(run_dir, state)
    final, manual = kept["mean_total_s"], state.manual["mean_total_s"]
    which = (
        f"the evaluation at episode {kept['episode']}" if settings.keep == "best" else "the end"
    )
    early = f", stopped early for the {minutes:g}-minute budget" if state.stopped_early else ""
    print(f"wrote {out} ({state.episode} episodes{early}, {state.wall_s:.0f} s; the weights of "
          f"{which}); evaluation: {final:.1f} s mean total completion time, manual "
          f"{manual:.1f} s")  # fmt: skip
    print(f"learning curve: {run_dir / 'curve.json'} and curve.png")
    if report:
        print(format_report(report))
        print(f"report: {run_dir / 'report.json'}")
    how = f" --office {office}" if office else ""
    print(f"use it: ./run.sh --policy sarsa --weights {out}{how}")
    print(f"took {(time.perf_counter() - started) / 60:.1f} minutes")
    return 0
