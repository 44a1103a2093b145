#!/usr/bin/env python3
"""PyTorch's time for one TD3 update on the shapes learner_benchmark times our Td3::update on.

The update is the one src/tla_core/src/agents/td3.cpp computes, pass for pass: the target from the
target actor (smoothed by clipped noise) and the smaller of the two target critics; both critics
fitted to it by Adam on mse(Q1, y) + mse(Q2, y); and on every 2nd update (counted from 1, so the
2nd, 4th, ...) the actor by Adam on -mean Q1(s, pi(s)), then the three targets moved by Polyak
averaging. Like learner_benchmark, the time is the mean over a run of consecutive updates (an even
number, so half of them carry the actor step), on float32 batches of 256 with one BLAS thread.

Prints one header line and one line per shape, for learner_benchmark to parse:
  torch_td3_reference torch=1.13.0 threads=1 repetitions=5 iterations=120 warmup=40
  torch_td3_update shape=Hopper ms=8.412
The figure is the median over the repetitions of the mean wall time of one update.

  python3 src/tla_core/bench/torch_td3_reference.py [--shapes Hopper,Ant] [--repetitions 5]
"""
import argparse
import copy
import os
import re
import statistics
import sys
import time

# name -> (state_dim, action_dim), as kShapes in learner_benchmark.cpp.
SHAPES = {"Pendulum": (3, 1), "Hopper": (11, 3), "Ant": (111, 8)}
HIDDEN = (400, 300)
BATCH = 256
BATCH_COUNT = 16  # learner_benchmark cycles through 16 batches too
MAX_ACTION = 1.0  # as make_td3 in learner_benchmark.cpp
LEARNING_RATE = 3e-4
DISCOUNT = 0.99
POLYAK = 0.005
POLICY_NOISE = 0.2  # times MAX_ACTION
NOISE_CLIP = 0.5  # times MAX_ACTION
POLICY_FREQUENCY = 2
EXIT_NO_TORCH = 3


def parse_args():
    parser = argparse.ArgumentParser(
        description="Time one TD3 update in PyTorch on learner_benchmark's shapes (400-300 networks, "
        "batch 256, float32, one thread; OPENBLAS_NUM_THREADS, if set, gives the thread count).")
    parser.add_argument("--shapes", default=",".join(SHAPES),
                        help="comma-separated subset of %s (default: all)" % ",".join(SHAPES))
    parser.add_argument("--repetitions", type=int, default=5,
                        help="timed runs per shape; the median is printed (default: 5)")
    parser.add_argument("--iterations", type=int, default=120,
                        help="updates per timed run, even so that half carry the actor step (default: 120)")
    parser.add_argument("--warmup", type=int, default=40,
                        help="untimed updates per shape before the timed runs (default: 40)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the weights, batches and noise")
    parser.add_argument("--verbose", action="store_true",
                        help="also print the BLAS PyTorch was built with and the one it loaded")
    args = parser.parse_args()
    args.shapes = [name.strip() for name in args.shapes.split(",") if name.strip()]
    for name in args.shapes:
        if name not in SHAPES:
            parser.error("--shapes: unknown shape '%s' (expected some of %s)" % (name, ",".join(SHAPES)))
    if args.repetitions < 1:
        parser.error("--repetitions: expected >= 1")
    if args.iterations < 2 or args.iterations % 2 != 0:
        parser.error("--iterations: expected an even number >= 2 (half the updates carry the actor step)")
    if args.warmup < 0:
        parser.error("--warmup: expected >= 0")
    return args


def blas_threads():
    value = os.environ.get("OPENBLAS_NUM_THREADS")
    return int(value) if value else 1


def build(torch, state_dim, action_dim):
    """The actor, the twin critics, their targets (copies) and one Adam per trained network."""
    nn = torch.nn

    def mlp(inputs, outputs):
        # nn.Linear's default initialisation is U(-1/sqrt(in), 1/sqrt(in)) for weights and biases,
        # the one Mlp::init_uniform draws.
        return nn.Sequential(nn.Linear(inputs, HIDDEN[0]), nn.ReLU(), nn.Linear(HIDDEN[0], HIDDEN[1]), nn.ReLU(),
                             nn.Linear(HIDDEN[1], outputs))

    nets = {"actor": mlp(state_dim, action_dim), "critic1": mlp(state_dim + action_dim, 1),
            "critic2": mlp(state_dim + action_dim, 1)}
    for name in list(nets):
        nets[name + "_target"] = copy.deepcopy(nets[name])
        for p in nets[name + "_target"].parameters():
            p.requires_grad_(False)
    # One optimiser per network, as Td3 holds; Adam's defaults (betas, eps 1e-8) are AdamConfig's.
    optimizers = {name: torch.optim.Adam(nets[name].parameters(), lr=LEARNING_RATE)
                  for name in ("actor", "critic1", "critic2")}
    return nets, optimizers


def make_update(torch, nets, optimizers):
    actor, critic1, critic2 = nets["actor"], nets["critic1"], nets["critic2"]
    actor_target, critic1_target, critic2_target = nets["actor_target"], nets["critic1_target"], nets["critic2_target"]
    actor_params = list(actor.parameters())
    # (target, source) pairs in Td3's order: critic 1, critic 2, actor.
    polyak_pairs = [(t, s) for name in ("critic1", "critic2", "actor")
                    for t, s in zip(nets[name + "_target"].parameters(), nets[name].parameters())]
    functional = torch.nn.functional
    iterations = [0]

    def act(net, state):
        return MAX_ACTION * torch.tanh(net(state))

    def update(state, action, next_state, reward, not_done):
        iterations[0] += 1
        with torch.no_grad():
            # y = r + not_done * discount * min(Q1', Q2')(s', clip(pi'(s') + clip(noise)))
            next_action = act(actor_target, next_state)
            noise = (torch.randn_like(next_action) * (POLICY_NOISE * MAX_ACTION)).clamp_(
                -NOISE_CLIP * MAX_ACTION, NOISE_CLIP * MAX_ACTION)
            next_action = (next_action + noise).clamp_(-MAX_ACTION, MAX_ACTION)
            joint = torch.cat((next_state, next_action), dim=1)
            target = reward + not_done * DISCOUNT * torch.min(critic1_target(joint), critic2_target(joint))

        joint = torch.cat((state, action), dim=1)
        critic_loss = functional.mse_loss(critic1(joint), target) + functional.mse_loss(critic2(joint), target)
        optimizers["critic1"].zero_grad(set_to_none=True)
        optimizers["critic2"].zero_grad(set_to_none=True)
        critic_loss.backward()
        optimizers["critic1"].step()
        optimizers["critic2"].step()

        if iterations[0] % POLICY_FREQUENCY != 0:
            return
        actor_loss = -critic1(torch.cat((state, act(actor, state)), dim=1)).mean()
        optimizers["actor"].zero_grad(set_to_none=True)
        # Gradients for the actor's parameters only: Td3 passes the critic's input gradient back
        # and computes no weight gradient for the critic in this step, and so does autograd here.
        actor_loss.backward(inputs=actor_params)
        optimizers["actor"].step()

        with torch.no_grad():
            # lerp: target + tau (source - target) = tau source + (1 - tau) target, one pass as Td3.
            for t, s in polyak_pairs:
                t.lerp_(s, POLYAK)

    return update


def random_batches(torch, state_dim, action_dim, generator):
    """Uniform(-1, 1) states, actions and rewards, not_done all ones, as learner_benchmark's.

    Several batches cycled: one batch repeated would be fitted ever more closely and drive the
    gradients into denormal floats, which time the CPU's slow path instead of the update."""
    def uniform(rows, cols):
        return torch.rand(rows, cols, generator=generator) * 2.0 - 1.0

    return [(uniform(BATCH, state_dim), uniform(BATCH, action_dim), uniform(BATCH, state_dim), uniform(BATCH, 1),
             torch.ones(BATCH, 1)) for _ in range(BATCH_COUNT)]


def time_shape(torch, name, args):
    state_dim, action_dim = SHAPES[name]
    torch.manual_seed(args.seed)
    nets, optimizers = build(torch, state_dim, action_dim)
    update = make_update(torch, nets, optimizers)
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


def print_blas(torch):
    built = re.findall(r"\b(?:BLAS|LAPACK)_INFO=[^,\s]+", torch.__config__.show())
    print("torch_blas " + (" ".join(built) if built else "(not in torch.__config__.show())"))
    # BLAS_INFO=generic means whichever libblas.so.3 the system links (Debian's alternatives).
    with open("/proc/self/maps") as maps:
        loaded = sorted({line.split()[-1] for line in maps if "blas" in line.lower() and "/" in line})
    print("torch_blas_loaded " + (" ".join(loaded) if loaded else "(none mapped)"))


def main():
    args = parse_args()
    threads = blas_threads()
    # Debian's torch calls the system's OpenBLAS (pthread build), which takes its thread count
    # from the environment when it loads, so the variable is set before the import; set_num_threads
    # covers torch's own OpenMP loops.
    os.environ["OPENBLAS_NUM_THREADS"] = str(threads)
    try:
        import torch
    except ImportError:
        print("torch_td3_reference.py: PyTorch is not installed for %s; install python3-torch "
              "(scripts/install.sh)" % sys.executable, file=sys.stderr)
        return EXIT_NO_TORCH
    torch.set_num_threads(threads)
    torch.set_num_interop_threads(1)
    torch.set_default_dtype(torch.float32)
    print("torch_td3_reference torch=%s threads=%d repetitions=%d iterations=%d warmup=%d"
          % (torch.__version__, torch.get_num_threads(), args.repetitions, args.iterations, args.warmup), flush=True)
    if args.verbose:
        print_blas(torch)
    for name in args.shapes:
        print("torch_td3_update shape=%s ms=%.3f" % (name, time_shape(torch, name, args)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
