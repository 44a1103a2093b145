"""A campaign spec: envs x algorithms x seeds, with configs and overrides, expanded into runs."""
import os

import yaml

from .paths import CONFIG_DIR

GROUP_KEYS = ('envs', 'algos', 'seeds', 'config', 'variant', 'overrides')
# tla_train's --algo names (tla_core/src/tla/algorithm.cpp): a typo fails here, not hours into a campaign.
ALGOS = ('tla', 'td3', 'td3_ea', 'temporl', 'q', 'q_ea', 'tla_tabular')


class SpecError(Exception):
    """A spec that cannot be run: exit status 2."""


class Run:
    """One (env, algorithm, seed) of a spec: its name in the run and results directories, its
    config file and overrides, and the tla_train command that starts or resumes it."""

    def __init__(self, env, algo, seed, config, variant, overrides):
        self.env, self.algo, self.seed = env, algo, seed
        self.config, self.overrides = config, overrides
        self.cell = env + ('-' + variant if variant else '')  # the env as the tables name it
        self.name = '%s/%s/seed%d' % (self.cell, algo, seed)
        self.steps = overrides.get('steps')  # the run's length
        if self.steps is None:
            with open(config) as f:
                self.steps = (yaml.safe_load(f) or {}).get('steps')

    def command(self, run_dir, tla_train):
        if os.path.exists(os.path.join(run_dir, 'config.yaml')):
            return [tla_train, '--resume', run_dir]
        args = [tla_train, '--env', self.env, '--algo', self.algo, '--seed', str(self.seed),
                '--config', self.config, '--run-dir', run_dir]
        for key, value in self.overrides.items():
            args += ['--set', '%s=%s' % (key, override_text(value))]
        return args


def override_text(value):
    return ','.join(str(v) for v in value) if isinstance(value, list) else str(value)


def seeds_of(value, where):
    if isinstance(value, int) and not isinstance(value, bool) and value >= 1:
        return list(range(value))
    if isinstance(value, list) and value and all(isinstance(s, int) and s >= 0 for s in value):
        return value
    raise SpecError('%s: seeds: expected a count >= 1 or a list of seeds >= 0, got %r' % (where, value))


def load_spec(path):
    """(name, runs) of the spec at path; SpecError names the field that is wrong."""
    try:
        with open(path) as f:
            spec = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise SpecError('%s: %s' % (path, e))
    if not isinstance(spec, dict) or not isinstance(spec.get('groups'), list) or not spec['groups']:
        raise SpecError('%s: expected a mapping with a non-empty list "groups"' % path)
    name = spec.get('name') or os.path.splitext(os.path.basename(path))[0]
    runs, names = [], set()
    for i, group in enumerate(spec['groups']):
        where = '%s: groups[%d]' % (path, i)
        if not isinstance(group, dict):
            raise SpecError('%s: expected a mapping' % where)
        unknown = set(group) - set(GROUP_KEYS)
        if unknown:
            raise SpecError('%s: unknown keys %s; expected %s' % (where, ', '.join(sorted(unknown)), ', '.join(GROUP_KEYS)))
        for key in ('envs', 'algos'):
            if not isinstance(group.get(key), list) or not group[key]:
                raise SpecError('%s: %s: expected a non-empty list' % (where, key))
        unknown = [a for a in group['algos'] if a not in ALGOS]
        if unknown:
            raise SpecError('%s: algos: unknown %s; expected some of %s' % (where, ', '.join(map(str, unknown)),
                                                                          ', '.join(ALGOS)))
        overrides = group.get('overrides') or {}
        if not isinstance(overrides, dict):
            raise SpecError('%s: overrides: expected a mapping of config keys' % where)
        for env in group['envs']:
            config = os.path.join(CONFIG_DIR, group.get('config') or env + '.yaml')
            if not os.path.exists(config):
                raise SpecError('%s: config: no file %s' % (where, config))
            for algo in group['algos']:
                for seed in seeds_of(group.get('seeds'), where):
                    run = Run(env, algo, seed, config, group.get('variant'), overrides)
                    if run.name in names:
                        raise SpecError('%s: the run %s is listed twice' % (where, run.name))
                    names.add(run.name)
                    runs.append(run)
    # Seed by seed: every env and algorithm's first seed before any second one, so that a
    # campaign stopped early still has a row for each cell.
    order = {id(run): i for i, run in enumerate(runs)}
    runs.sort(key=lambda run: (run.seed, order[id(run)]))
    return name, runs
