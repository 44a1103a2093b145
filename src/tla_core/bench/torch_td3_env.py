#!/usr/bin/env python3
"""A PyTorch TD3 with the authors' code's settings (shared/reference/reference-implementation.md:
400-300 ReLU networks, Adam 3e-4, batch 256, gamma 0.99, Polyak 0.005, target noise 0.2 clipped at
0.5, the actor and targets every 2nd update, exploration N(0, 0.1), uniform random actions for the
first start steps), training on our envs through their C interface (tla_core/envs/c_api.h).
The update is bench/torch_reference.py's Td3, which bench_torch_reference_test checks against our
td3.cpp pass for pass; the loop around it (exploration, replay, sampling) is written here.

It checks a result of our TD3 with the same algorithm and env in another implementation (PyTorch's
kernels, autograd and Adam) with other random streams. Per seed it prints the final evaluation (10
deterministic episodes on the env seeded seed + 100: mean return, length, and jerk per step as
metrics/episode_metrics.h counts it), how many distinct actions it took and the share of its steps
whose action is saturated (tanh rounded to exactly +-1, where the gradient through it is 0). With
--eval-every N, the same line for the actor after every N steps ("step N": N steps taken, the
update of step N not yet, so one update short of a --steps N run). The last line counts the seeds
whose evaluation episodes last under --short steps on average (on InvertedDoublePendulum: the
actor pushes the cart to one side and the poles fall).

  python3 src/tla_core/bench/torch_td3_env.py --env InvertedDoublePendulum-v2 --seeds 0-19 --steps 3000
  python3 src/tla_core/bench/torch_td3_env.py --seeds 0 --steps 100000 --eval-every 5000  # a learning curve

Needs python3-torch and the workspace's libtla_core.so (source devel/setup.bash, or --library).
"""
import argparse
import ctypes
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import torch_reference  # noqa: E402  (beside this file)


class EnvError(Exception):
    pass


class Env:
    """One of our envs through the C interface."""
    _lib = None

    @classmethod
    def load(cls, library):
        lib = ctypes.CDLL(library)
        lib.tla_env_new.restype = ctypes.c_void_p
        lib.tla_env_new.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_size_t]
        lib.tla_env_free.argtypes = [ctypes.c_void_p]
        for name in ('tla_env_observation_size', 'tla_env_action_size', 'tla_env_max_episode_steps'):
            getattr(lib, name).argtypes = [ctypes.c_void_p]
        lib.tla_env_action_bounds.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
        lib.tla_env_reset.argtypes = [ctypes.c_void_p, ctypes.c_ulonglong, ctypes.c_int, ctypes.c_void_p,
                                      ctypes.c_char_p, ctypes.c_size_t]
        lib.tla_env_step.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p,
                                     ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int),
                                     ctypes.POINTER(ctypes.c_int), ctypes.c_char_p, ctypes.c_size_t]
        cls._lib = lib

    def __init__(self, name):
        self._error = ctypes.create_string_buffer(512)
        self._handle = self._lib.tla_env_new(name.encode(), self._error, len(self._error))
        if not self._handle:
            raise EnvError(self._error.value.decode())
        self.observation_size = self._lib.tla_env_observation_size(self._handle)
        self.action_size = self._lib.tla_env_action_size(self._handle)
        self.action_low = np.zeros(self.action_size, dtype=np.float32)
        self.action_high = np.zeros(self.action_size, dtype=np.float32)
        self._lib.tla_env_action_bounds(self._handle, self.action_low.ctypes.data, self.action_high.ctypes.data)
        self._observation = np.zeros(self.observation_size, dtype=np.float32)
        self._reward, self._terminal, self._truncated = ctypes.c_double(), ctypes.c_int(), ctypes.c_int()

    def __del__(self):
        if getattr(self, '_handle', None):
            self._lib.tla_env_free(self._handle)

    def reset(self, seed=None):
        if self._lib.tla_env_reset(self._handle, seed or 0, seed is not None, self._observation.ctypes.data,
                                   self._error, len(self._error)):
            raise EnvError(self._error.value.decode())
        return self._observation.copy()

    def step(self, action):
        action = np.ascontiguousarray(action, dtype=np.float32)
        if self._lib.tla_env_step(self._handle, action.ctypes.data, action.size, self._observation.ctypes.data,
                                  ctypes.byref(self._reward), ctypes.byref(self._terminal),
                                  ctypes.byref(self._truncated), self._error, len(self._error)):
            raise EnvError(self._error.value.decode())
        return self._observation.copy(), self._reward.value, bool(self._terminal.value), bool(self._truncated.value)


def train(torch, env_name, seed, steps, start_steps, eval_every=0, on_evaluation=None):
    """The trained actor; with eval_every, on_evaluation(step, actor) after every eval_every steps before the last."""
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    env = Env(env_name)
    max_action = float(env.action_high[0])  # the reference's envs have one symmetric bound
    agent = torch_reference.Td3(torch, env.observation_size, env.action_size, max_action=max_action)
    states = np.zeros((steps, env.observation_size), np.float32)
    actions = np.zeros((steps, env.action_size), np.float32)
    rewards = np.zeros((steps, 1), np.float32)
    next_states = np.zeros_like(states)
    not_done = np.zeros((steps, 1), np.float32)

    state = env.reset(seed)
    for t in range(steps):
        if t < start_steps:
            action = rng.uniform(env.action_low, env.action_high)
        else:
            with torch.no_grad():
                action = torch_reference.act(torch, agent.actor, torch.from_numpy(state)[None], max_action)[0].numpy()
            action = np.clip(action + rng.normal(0.0, 0.1 * max_action, env.action_size), -max_action, max_action)
        next_state, reward, terminal, truncated = env.step(action)
        states[t], actions[t], rewards[t], next_states[t] = state, action, reward, next_state
        not_done[t] = 0.0 if terminal else 1.0  # the time limit bootstraps
        state = env.reset() if terminal or truncated else next_state
        # Before step t's update: where the published curves were taken, so they stay reproducible.
        if eval_every and (t + 1) % eval_every == 0 and t + 1 < steps:
            on_evaluation(t + 1, agent.actor)
        if t < start_steps:
            continue
        index = rng.integers(0, t + 1, torch_reference.BATCH)
        s, a, r, s2, nd = (torch.from_numpy(x[index]) for x in (states, actions, rewards, next_states, not_done))
        agent.update(s, a, s2, r, nd)
    return agent.actor


def evaluate(torch, env_name, seed, actor, episodes=10):
    env = Env(env_name)
    max_action = float(env.action_high[0])
    returns, lengths, jerks, executed, saturated = [], [], [], [], 0
    observation = env.reset(seed + 100)
    for episode in range(episodes):
        if episode:
            observation = env.reset()
        total, length, change, previous, done = 0.0, 0, 0.0, None, False
        while not done:
            with torch.no_grad():
                squashed = torch.tanh(actor(torch.from_numpy(observation)[None]))[0].numpy()
            saturated += int(np.all(np.abs(squashed) == 1.0))
            action = max_action * squashed
            executed.append(tuple(action.tolist()))
            if previous is not None:  # as metrics/episode_metrics.h: the first step has no jerk
                change += float(np.mean(np.abs(action - previous)))
            previous = action
            observation, reward, terminal, truncated = env.step(action)
            total += reward
            length += 1
            done = terminal or truncated
        returns.append(total)
        lengths.append(length)
        jerks.append(change / length)
    return (float(np.mean(returns)), float(np.mean(lengths)), float(np.mean(jerks)), len(set(executed)),
            saturated / len(executed))


def seed_list(text):
    seeds = []
    for part in text.split(','):
        low, _, high = part.partition('-')
        if not low.isdigit() or (high and not high.isdigit()):
            raise argparse.ArgumentTypeError("expected seeds like '0-19' or '3,4,6', got '%s'" % text)
        seeds.extend(range(int(low), int(high or low) + 1))
    return seeds


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split('\n\n', 1)[1])
    parser.add_argument('--env', default='InvertedDoublePendulum-v2')
    parser.add_argument('--seeds', type=seed_list, default=seed_list('0-19'), help="e.g. 0-19 or 3,4,6 (default 0-19)")
    parser.add_argument('--steps', type=int, default=3000, help='training steps per seed (default 3000)')
    parser.add_argument('--start-steps', type=int, default=1000, help='uniform random actions first (default 1000)')
    parser.add_argument('--short', type=float, default=5.0,
                        help='a seed counts as failed when its evaluation episodes last fewer steps on average (default 5)')
    parser.add_argument('--eval-every', type=int, default=0,
                        help='also evaluate every N training steps, a "seed S step N ..." line each (default 0: '
                             'only at the end); the evaluations draw nothing from the training\'s streams')
    parser.add_argument('--library', default='libtla_core.so', help='the workspace\'s tla_core library')
    args = parser.parse_args(argv)
    if args.eval_every < 0:
        parser.error('--eval-every: expected a step count >= 0, got %d' % args.eval_every)
    if args.steps <= args.start_steps or args.start_steps < 1:
        parser.error('--steps: expected more than --start-steps (%d) and --start-steps >= 1, got %d'
                     % (args.start_steps, args.steps))
    import torch
    torch.set_num_threads(1)
    try:
        Env.load(args.library)
        Env(args.env)  # an unknown name fails here, before any training
    except (OSError, EnvError) as e:
        print('torch_td3_env: %s' % e, file=sys.stderr)
        return 2
    print('torch_td3_env env=%s steps=%d start_steps=%d torch=%s' % (args.env, args.steps, args.start_steps,
                                                                    torch.__version__))
    failed = []
    for seed in args.seeds:
        def report(step, actor, seed=seed):
            mean_return, mean_length, jerk, distinct, saturated = evaluate(torch, args.env, seed, actor)
            print('seed %d step %d return %.2f length %.1f jerk %.3f distinct_actions %d saturated %.3f' % (
                seed, step, mean_return, mean_length, jerk, distinct, saturated), flush=True)

        actor = train(torch, args.env, seed, args.steps, args.start_steps, args.eval_every, report)
        mean_return, mean_length, jerk, distinct, saturated = evaluate(torch, args.env, seed, actor)
        if mean_length < args.short:
            failed.append(seed)
        print('seed %d return %.2f length %.1f jerk %.3f distinct_actions %d saturated %.3f%s' % (
            seed, mean_return, mean_length, jerk, distinct, saturated, ' short' if mean_length < args.short else ''),
              flush=True)
    print('short %d of %d seeds (evaluation episodes under %g steps): %s' % (
        len(failed), len(args.seeds), args.short, ' '.join(map(str, failed)) or '-'))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
