"""What plot_run and gate_values share: reading a run directory's config.yaml and the node graph's
bags (the recorder's episodes.bag, evaluate.launch's evaluation.bag), with errors that name the file.

Each function that can warn takes `note`, the calling tool's function for a message on stderr.
"""
import glob
import os

CONFIG = 'config.yaml'


class InputError(Exception):
    """A missing or unreadable input file: the tools exit with status 1."""


def read_config(run_dir, note):
    """The top-level keys of config.yaml, or {} when the run has none."""
    path = os.path.join(run_dir, CONFIG)
    if not os.path.isfile(path):
        return {}
    try:
        import yaml  # python3-yaml, a dependency of python3-rosbag
        with open(path) as f:
            config = yaml.safe_load(f)
        return config if isinstance(config, dict) else {}
    except ImportError:
        pass
    except Exception as e:  # malformed: warned, and the caller treats it as missing
        note('%s: %s: config ignored' % (path, e))
        return {}
    config = {}
    with open(path) as f:  # without PyYAML: the flat "key: value" lines the trainer writes
        for line in f:
            if line[:1].isspace() or ':' not in line or line.lstrip().startswith('#'):
                continue
            key, value = line.split(':', 1)
            config[key.strip()] = value.strip().strip('"\'')
    return config


def pick_bag(run_dir, bag_option, note):
    """The bag to read: bag_option if given, else the newest *.bag in run_dir, or None when it has none."""
    if bag_option:
        if not os.path.isfile(bag_option):
            raise InputError('missing %s (given with --bag)' % bag_option)
        return bag_option
    bags = sorted(glob.glob(os.path.join(run_dir, '*.bag')))
    if not bags:
        return None
    bag = max(bags, key=os.path.getmtime)
    if len(bags) > 1:
        note('%d bags in %s: reading the newest, %s (choose one with --bag)'
             % (len(bags), run_dir, os.path.basename(bag)))
    return bag


def open_bag(bag_path):
    """The bag, opened for reading (use it in a with statement)."""
    try:
        import rosbag  # only here, so that what needs no bag needs no ROS
    except ImportError as e:
        raise InputError('reading %s needs python3-rosbag (%s): source devel/setup.bash' % (bag_path, e))
    try:
        return rosbag.Bag(bag_path)
    except rosbag.ROSBagUnindexedException:
        raise InputError('%s is not indexed (still being recorded, or the recorder did not close it): run "rosbag reindex %s"'
                         % (bag_path, bag_path))
    except Exception as e:
        raise InputError('cannot read %s: %s' % (bag_path, e))


def pick_topic(bag, bag_path, msg_type, preferred, note):
    """The bag's topic of msg_type: preferred if the bag has it, else the first; InputError if none."""
    info = bag.get_type_and_topic_info()
    topics = sorted(topic for topic, t in info.topics.items() if t.msg_type == msg_type)
    if not topics:
        raise InputError('%s has no %s topic (its topics: %s)' % (bag_path, msg_type, ', '.join(sorted(info.topics)) or 'none'))
    topic = preferred if preferred in topics else topics[0]
    if len(topics) > 1:
        note('%s holds several %s topics (%s): reading %s' % (bag_path, msg_type, ', '.join(topics), topic))
    return topic


def episode_stats(bag, ns):
    """{episode: tla_msgs/EpisodeStats} from the bag's <ns>/episode topic ({} when it has none)."""
    return {msg.episode: msg for _, msg, _ in bag.read_messages(topics=[ns + '/episode'])}


def id_list(ids, few=4):
    """Episode ids for a message: all of them, or the first and last few."""
    ids = list(ids)
    if len(ids) <= 2 * few + 1:
        return ', '.join(str(i) for i in ids)
    return '%s, ..., %s' % (', '.join(str(i) for i in ids[:few]), ', '.join(str(i) for i in ids[-few:]))
