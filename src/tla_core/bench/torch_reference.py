#!/usr/bin/env python3
"""PyTorch's time for one TD3 update and one TLA step, on the shapes learner_benchmark times ours on.

The TD3 update is the one src/tla_core/src/agents/td3.cpp computes, pass for pass: the target from
the target actor (smoothed by clipped noise) and the smaller of the two target critics; both
critics fitted to it by Adam on mse(Q1, y) + mse(Q2, y); and on every 2nd update (counted from 1,
so the 2nd, 4th, ...) the actor by Adam on -mean Q1(s, pi(s)), then the three targets moved by
Polyak averaging.
The TLA step is the learner's (src/tla_core/src/tla/agent_updates.cpp): the slow TD3's update,
then the gate's (src/tla_core/src/agents/gate_q.cpp: its Q network on (state, held action) fitted
by Adam on the chosen output to r + not_done * discount * Q1'(s', pi'(s')), the slow TD3's
targets, already moved), then the fast TD3's, all on the same batch as learner_benchmark's.
Like learner_benchmark, the time is the mean over a run of consecutive updates (an even number,
so half of them carry the actor step), on float32 batches of 256.

--threads sets OpenBLAS's threads, which compute PyTorch's matrix products. PyTorch's own
OpenMP loops stay on one thread: with both on two threads a TD3 update took about 1.8 times as
long here as on one, with OpenBLAS alone on two it took 25 % less. Denormals are flushed to zero,
as our learner flushes them.

Prints one header line and one line per update and shape, for bench/torch_comparison.cpp to parse:
  torch_reference torch=1.13.0 threads=1 repetitions=5 iterations=60 warmup=20
  torch_update update=td3 shape=Hopper ms=19.412
The figure is the median over the repetitions of the mean wall time of one update.

--check FILE runs instead the TD3 and gate updates a JSON file describes (initial weights, each
update's batch and our losses, the weights our code ended on; test/bench/torch_reference_test.cpp
writes it) and prints "torch_check ok" if PyTorch's losses and final weights are ours, else what
differs, and exits 1.

  python3 src/tla_core/bench/torch_reference.py [--updates td3,tla] [--shapes Hopper,Ant] [--threads 2]
"""
import argparse
import copy
import json
import os
import re
import statistics
import struct
import sys
import time

# name -> (state_dim, action_dim), as kShapes in learner_workload.h.
SHAPES = {"Pendulum": (3, 1), "Hopper": (11, 3), "Ant": (111, 8)}
UPDATES = ("td3", "tla")
HIDDEN = (400, 300)
BATCH = 256
BATCH_COUNT = 16  # learner_workload cycles through 16 batches too
MAX_ACTION = 1.0  # as learner_benchmark's TD3
LEARNING_RATE = 3e-4
DISCOUNT = 0.99  # TD3's and the gate's
POLYAK = 0.005  # the TD3 targets'; the gate's target is the slow TD3's
POLICY_NOISE = 0.2  # times the action bound (Td3.max_action, MAX_ACTION by default)
NOISE_CLIP = 0.5  # times the action bound
POLICY_FREQUENCY = 2
EXIT_NO_TORCH = 3


def parse_args():
    parser = argparse.ArgumentParser(
        description="Time one TD3 update and one TLA step (slow TD3, gate, fast TD3) in PyTorch on "
        "learner_benchmark's shapes: 400-300 networks, batches of 256, float32.")
    parser.add_argument("--updates", default=",".join(UPDATES),
                        help="comma-separated subset of %s (default: both)" % ",".join(UPDATES))
    parser.add_argument("--shapes", default=",".join(SHAPES),
                        help="comma-separated subset of %s (default: all)" % ",".join(SHAPES))
    parser.add_argument("--threads", type=int, default=None,
                        help="OpenBLAS threads (default: OPENBLAS_NUM_THREADS, else 1); "
                        "PyTorch's own loops stay on one")
    parser.add_argument("--repetitions", type=int, default=5,
                        help="timed runs per update and shape; the median is printed (default: 5)")
    parser.add_argument("--iterations", type=int, default=60,
                        help="updates per timed run, even so that half carry the actor step (default: 60)")
    parser.add_argument("--warmup", type=int, default=20,
                        help="untimed updates per update and shape before the timed runs (default: 20)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the weights, batches and noise")
    parser.add_argument("--verbose", action="store_true",
                        help="also print the BLAS PyTorch was built with and the one it loaded")
    parser.add_argument("--check", metavar="FILE",
                        help="instead of timing, check that PyTorch's updates end on the weights in FILE")
    args = parser.parse_args()
    args.updates = subset(parser, "--updates", args.updates, UPDATES)
    args.shapes = subset(parser, "--shapes", args.shapes, SHAPES)
    if args.threads is None:
        value = os.environ.get("OPENBLAS_NUM_THREADS", "1")
        if not value.isdigit() or int(value) < 1:
            parser.error("OPENBLAS_NUM_THREADS: expected a whole number >= 1, got '%s'" % value)
        args.threads = int(value)
    if args.threads < 1:
        parser.error("--threads: expected >= 1, got %d" % args.threads)
    if args.repetitions < 1:
        parser.error("--repetitions: expected >= 1")
    if args.iterations < 2 or args.iterations % 2 != 0:
        parser.error("--iterations: expected an even number >= 2 (half the updates carry the actor step)")
    if args.warmup < 0:
        parser.error("--warmup: expected >= 0")
    return args


def subset(parser, flag, value, known):
    names = [name.strip() for name in value.split(",") if name.strip()]
    for name in names:
        if name not in known:
            parser.error("%s: unknown name '%s' (expected some of %s)" % (flag, name, ",".join(known)))
    return names


def mlp(torch, inputs, outputs, hidden):
    # nn.Linear's default initialisation is U(-1/sqrt(in), 1/sqrt(in)) for weights and biases,
    # the one Mlp::init_uniform draws.
    nn = torch.nn
    return nn.Sequential(nn.Linear(inputs, hidden[0]), nn.ReLU(), nn.Linear(hidden[0], hidden[1]), nn.ReLU(),
                         nn.Linear(hidden[1], outputs))


def frozen_copy(net):
    target = copy.deepcopy(net)
    for p in target.parameters():
        p.requires_grad_(False)
    return target


def act(torch, net, state, max_action=MAX_ACTION):
    return max_action * torch.tanh(net(state))


class Td3:
    """The actor, the twin critics, their targets (copies) and one Adam per trained network, as Td3 holds."""

    def __init__(self, torch, state_dim, action_dim, hidden=HIDDEN, policy_noise=POLICY_NOISE, polyak=POLYAK,
                 max_action=MAX_ACTION):
        self.torch = torch
        self.max_action = max_action  # the env's bound (bench/torch_td3_env.py); the benchmark's is 1
        self.policy_noise = policy_noise
        self.polyak = polyak
        self.actor = mlp(torch, state_dim, action_dim, hidden)
        self.critic1 = mlp(torch, state_dim + action_dim, 1, hidden)
        self.critic2 = mlp(torch, state_dim + action_dim, 1, hidden)
        self.actor_target, self.critic1_target, self.critic2_target = (
            frozen_copy(n) for n in (self.actor, self.critic1, self.critic2))
        # Adam's defaults (betas, eps 1e-8) are AdamConfig's.
        self.optimizers = [torch.optim.Adam(n.parameters(), lr=LEARNING_RATE)
                           for n in (self.critic1, self.critic2, self.actor)]
        self.actor_params = list(self.actor.parameters())
        # (target, source) pairs in Td3's order: critic 1, critic 2, actor.
        self.polyak_pairs = [pair for t, s in ((self.critic1_target, self.critic1), (self.critic2_target, self.critic2),
                                               (self.actor_target, self.actor))
                             for pair in zip(t.parameters(), s.parameters())]
        self.iterations = 0

    def update(self, state, action, next_state, reward, not_done):
        """The critics' loss, and the actor's on an update with the actor step (else None)."""
        torch = self.torch
        functional = torch.nn.functional
        critic1_optimizer, critic2_optimizer, actor_optimizer = self.optimizers
        self.iterations += 1
        with torch.no_grad():
            # y = r + not_done * discount * min(Q1', Q2')(s', clip(pi'(s') + clip(noise)))
            bound = self.max_action
            next_action = act(torch, self.actor_target, next_state, bound)
            noise = (torch.randn_like(next_action) * (self.policy_noise * bound)).clamp_(-NOISE_CLIP * bound,
                                                                                         NOISE_CLIP * bound)
            next_action = (next_action + noise).clamp_(-bound, bound)
            joint = torch.cat((next_state, next_action), dim=1)
            target = reward + not_done * DISCOUNT * torch.min(self.critic1_target(joint), self.critic2_target(joint))

        joint = torch.cat((state, action), dim=1)
        critic_loss = (functional.mse_loss(self.critic1(joint), target) +
                       functional.mse_loss(self.critic2(joint), target))
        critic1_optimizer.zero_grad(set_to_none=True)
        critic2_optimizer.zero_grad(set_to_none=True)
        critic_loss.backward()
        critic1_optimizer.step()
        critic2_optimizer.step()

        if self.iterations % POLICY_FREQUENCY != 0:
            return critic_loss.detach(), None
        actor_loss = -self.critic1(torch.cat((state, act(torch, self.actor, state, self.max_action)), dim=1)).mean()
        actor_optimizer.zero_grad(set_to_none=True)
        # Gradients for the actor's parameters only: Td3 passes the critic's input gradient back
        # and computes no weight gradient for the critic in this step, and so does autograd here.
        actor_loss.backward(inputs=self.actor_params)
        actor_optimizer.step()

        with torch.no_grad():
            # lerp: target + tau (source - target) = tau source + (1 - tau) target, one pass as Td3.
            for t, s in self.polyak_pairs:
                t.lerp_(s, self.polyak)
        return critic_loss.detach(), actor_loss.detach()


class Gate:
    """GateQ with its defaults: a Q network over the 2 choices, bootstrapped on the slow TD3's targets."""

    def __init__(self, torch, state_dim, action_dim, hidden=HIDDEN):
        self.torch = torch
        self.network = mlp(torch, state_dim + action_dim, 2, hidden)
        self.optimizer = torch.optim.Adam(self.network.parameters(), lr=LEARNING_RATE)

    def update(self, batch, choice, bootstrap):
        torch = self.torch
        state, action, next_state, reward, not_done = batch
        with torch.no_grad():
            next_action = act(torch, bootstrap.actor_target, next_state, bootstrap.max_action)
            next_value = bootstrap.critic1_target(torch.cat((next_state, next_action), dim=1))
            target = reward + not_done * DISCOUNT * next_value
        # MSE on the chosen output only; the other output gets no gradient.
        chosen = self.network(torch.cat((state, action), dim=1)).gather(1, choice)
        loss = torch.nn.functional.mse_loss(chosen, target)
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        self.optimizer.step()
        return loss.detach()


def make_update(torch, name, state_dim, action_dim):
    """The update to time, as a function of (batch, choice)."""
    slow = Td3(torch, state_dim, action_dim)
    if name == "td3":
        return lambda batch, choice: slow.update(*batch)
    gate = Gate(torch, state_dim, action_dim)
    fast = Td3(torch, state_dim, action_dim)

    def tla_step(batch, choice):
        slow.update(*batch)
        gate.update(batch, choice, slow)  # after the slow update, before the fast one, as the learner
        fast.update(*batch)

    return tla_step


def random_batches(torch, state_dim, action_dim, generator):
    """Uniform(-1, 1) states, actions and rewards, not_done all ones, and random gate choices, as
    learner_benchmark's.

    Several batches cycled: one batch repeated would be fitted ever more closely and drive the
    gradients into denormal floats, which time the CPU's slow path instead of the update."""
    def uniform(rows, cols):
        return torch.rand(rows, cols, generator=generator) * 2.0 - 1.0

    return [((uniform(BATCH, state_dim), uniform(BATCH, action_dim), uniform(BATCH, state_dim), uniform(BATCH, 1),
              torch.ones(BATCH, 1)), torch.randint(0, 2, (BATCH, 1), generator=generator))
            for _ in range(BATCH_COUNT)]


def time_update(torch, update_name, shape_name, args):
    state_dim, action_dim = SHAPES[shape_name]
    torch.manual_seed(args.seed)
    update = make_update(torch, update_name, state_dim, action_dim)
    batches = random_batches(torch, state_dim, action_dim, torch.Generator().manual_seed(args.seed + 1))
    step = 0
    for _ in range(args.warmup):
        update(*batches[step % BATCH_COUNT])
        step += 1
    run_ms = []
    for _ in range(args.repetitions):
        start = time.perf_counter()
        for _ in range(args.iterations):
            update(*batches[step % BATCH_COUNT])
            step += 1
        run_ms.append((time.perf_counter() - start) * 1e3 / args.iterations)
    return statistics.median(run_ms)


def linear_layers(net):
    return [m for m in net if hasattr(m, "weight")]


def float32(value):
    return struct.unpack("f", struct.pack("f", value))[0]


def constant_failures(defaults):
    """Where the constants this script times with are not our defaults (compared as float32, as ours hold them)."""
    constants = {"learning_rate": LEARNING_RATE, "discount": DISCOUNT, "polyak": POLYAK, "policy_noise": POLICY_NOISE,
                 "noise_clip": NOISE_CLIP, "policy_frequency": POLICY_FREQUENCY, "gate_learning_rate": LEARNING_RATE,
                 "gate_discount": DISCOUNT}
    return ["constant %s: %r here, %r in ours" % (name, constants[name], ours)
            for name, ours in defaults.items() if float32(constants[name]) != float32(ours)]


def load_networks(torch, networks, saved):
    with torch.no_grad():
        for name, net in networks.items():
            for layer, layer_saved in zip(linear_layers(net), saved[name], strict=True):
                layer.weight.copy_(torch.tensor(layer_saved["weight"]))
                layer.bias.copy_(torch.tensor(layer_saved["bias"][0]))


def loss_failures(ours, critic_loss, actor_loss, gate_loss, index):
    """Where one update's losses are not ours; and the largest relative difference."""
    if (actor_loss is None) != (ours["actor"] is None):
        return (["update %d: actor step %s here, %s in ours"
                 % (index, "absent" if actor_loss is None else "present",
                    "absent" if ours["actor"] is None else "present")], 0.0)
    failures = []
    worst = 0.0
    for name, value in (("critic", critic_loss), ("actor", actor_loss), ("gate", gate_loss)):
        if value is None:
            continue
        # Relative: float32 sums over a batch agree to about 1e-7; a scaled loss or targets read
        # a step early differ by far more.
        relative = abs(value.item() - ours[name]) / max(abs(ours[name]), 1e-6)
        worst = max(worst, relative)
        if relative > 1e-5:
            failures.append("update %d: %s loss %.9g, ours %.9g (relative difference %.3g, tolerance 1e-05)"
                            % (index, name, value.item(), ours[name], relative))
    return failures, worst


def weight_failures(torch, networks, saved):
    """Where the networks' weights are not ours; and the largest difference."""
    # The two sides round differently, which leaves differences of about one float32 step of a
    # weight (3e-8 measured). A different update moves weights by a fraction of Adam's step
    # (the learning rate) or more: biases left out of the Polyak averaging moved them by 9e-6.
    tolerance = 5e-7
    failures = []
    worst = 0.0
    for name, net in networks.items():
        for index, (layer, layer_saved) in enumerate(zip(linear_layers(net), saved[name], strict=True)):
            # A bias is saved as a one-row matrix.
            for field, ours in (("weight", torch.tensor(layer_saved["weight"])),
                                ("bias", torch.tensor(layer_saved["bias"][0]))):
                difference = (getattr(layer, field).detach() - ours).abs().max().item()
                worst = max(worst, difference)
                if difference > tolerance:
                    failures.append("%s layer %d %s: max difference %.3g (tolerance %.3g)"
                                    % (name, index, field, difference, tolerance))
    return failures, worst


def check(torch, path):
    """Runs the updates of the file on its initial weights; 0 if the losses and weights are ours."""
    with open(path) as f:
        data = json.load(f)
    failures = constant_failures(data["defaults"])
    state_dim, action_dim, hidden = data["state_dim"], data["action_dim"], tuple(data["hidden"])
    td3 = Td3(torch, state_dim, action_dim, hidden=hidden, policy_noise=0.0, polyak=data["polyak"])
    gate = Gate(torch, state_dim, action_dim, hidden=hidden)
    networks = {"actor": td3.actor, "critic1": td3.critic1, "critic2": td3.critic2, "actor_target": td3.actor_target,
                "critic1_target": td3.critic1_target, "critic2_target": td3.critic2_target, "gate": gate.network}
    load_networks(torch, networks, data["initial"])
    worst_loss = 0.0
    for index, update in enumerate(data["updates"]):
        saved = update["batch"]
        batch = tuple(torch.tensor(saved[k]) for k in ("state", "action", "next_state", "reward", "not_done"))
        critic_loss, actor_loss = td3.update(*batch)
        gate_loss = gate.update(batch, torch.tensor(saved["choice"]).unsqueeze(1), td3)
        update_failures, worst = loss_failures(update["losses"], critic_loss, actor_loss, gate_loss, index)
        failures += update_failures
        worst_loss = max(worst_loss, worst)
    final_failures, worst_weight = weight_failures(torch, networks, data["final"])
    failures += final_failures
    for failure in failures:
        print("torch_check differs: " + failure)
    print("torch_check %s: %d TD3 and gate updates, largest relative difference of a loss %.3g, "
          "of a weight in the %d networks after them %.3g"
          % ("failed" if failures else "ok", len(data["updates"]), worst_loss, len(networks), worst_weight))
    return 1 if failures else 0


def print_blas(torch):
    built = re.findall(r"\b(?:BLAS|LAPACK)_INFO=[^,\s]+", torch.__config__.show())
    print("torch_blas " + (" ".join(built) if built else "(not in torch.__config__.show())"))
    # BLAS_INFO=generic means whichever libblas.so.3 the system links (Debian's alternatives).
    with open("/proc/self/maps") as maps:
        loaded = sorted({line.split()[-1] for line in maps if "blas" in line.lower() and "/" in line})
    print("torch_blas_loaded " + (" ".join(loaded) if loaded else "(none mapped)"))


def main():
    args = parse_args()
    # Debian's torch calls the system's OpenBLAS (pthread build), which takes its thread count
    # from the environment when it loads, so the variable is set before the import.
    os.environ["OPENBLAS_NUM_THREADS"] = str(args.threads)
    try:
        import torch
    except ImportError:
        print("torch_reference.py: PyTorch is not installed for %s; install python3-torch "
              "(scripts/install.sh)" % sys.executable, file=sys.stderr)
        return EXIT_NO_TORCH
    torch.set_num_threads(1)
    torch.set_num_interop_threads(1)
    torch.set_default_dtype(torch.float32)
    torch.set_flush_denormal(True)
    if args.check:
        return check(torch, args.check)
    print("torch_reference torch=%s threads=%d repetitions=%d iterations=%d warmup=%d"
          % (torch.__version__, args.threads, args.repetitions, args.iterations, args.warmup), flush=True)
    if args.verbose:
        print_blas(torch)
    for update_name in args.updates:
        for shape_name in args.shapes:
            print("torch_update update=%s shape=%s ms=%.3f"
                  % (update_name, shape_name, time_update(torch, update_name, shape_name, args)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
