"""Bad arguments raise Python exceptions carrying the C++ message; the interpreter survives every one."""
import pathlib
import re

import numpy as np
import pytest

import tandem
from conftest import BOXES, MINI


def test_bad_config_file_and_value():
    with pytest.raises(ValueError, match="no_such_config.yaml"):
        tandem.VecEnv(config="configs/no_such_config.yaml")
    with pytest.raises(ValueError, match=r"action\.v_max"):
        tandem.VecEnv(config=MINI, overrides=["action.v_max=nan"])
    with pytest.raises(ValueError, match="KEY=VALUE|="):
        tandem.VecEnv(config=MINI, overrides=["no_equals_sign"])


def test_bad_counts_and_seeds():
    with pytest.raises(ValueError, match=r"num_envs must be in \[1, 65536\], got 0"):
        tandem.VecEnv(config=MINI, num_envs=0)
    with pytest.raises(ValueError, match=r"seed must be in \[0, 2147483647\], got -1"):
        tandem.VecEnv(config=MINI, seed=-1)
    with pytest.raises(ValueError, match="threads must be"):
        tandem.VecEnv(config=MINI, threads=0)
    with pytest.raises(TypeError):
        tandem.VecEnv(config=MINI, num_envs="four")


def test_bad_scenario():
    with pytest.raises(ValueError, match="missing.yaml"):
        tandem.VecEnv(scenario="configs/scenarios/missing.yaml")


def test_bad_actions():
    env = tandem.VecEnv(scenario=BOXES, num_envs=2, seed=0, threads=1)
    env.reset()
    with pytest.raises(ValueError, match=r"actions must have shape \(2, 6\), got \(2, 5\)"):
        env.step(np.zeros((2, 5), np.float32))
    with pytest.raises(ValueError, match=r"got \(12,\)"):
        env.step(np.zeros(12, np.float32))
    with pytest.raises(TypeError, match="float array"):
        env.step(np.zeros((2, 6), np.int64))
    with pytest.raises(TypeError):
        env.step(None)
    with pytest.raises(ValueError, match="levels"):
        env.set_levels([0])
    env.step(np.zeros((2, 6), np.float32))  # still usable


def test_bad_policies_and_evaluations():
    with pytest.raises(ValueError, match="nothing.pt"):
        tandem.load_policy("models/nothing.pt")
    with pytest.raises(ValueError, match="nothing.mlp"):
        tandem.load_policy("models/nothing.mlp")
    with pytest.raises(ValueError, match="method must be ppo, mappo or mlp, got 'sac'"):
        tandem.load_policy("models/ppo_centralized.pt", method="sac")
    with pytest.raises(ValueError, match=r"trials must be in \[1, 100000\], got 0"):
        tandem.evaluate(scenario=BOXES, policy="scripted", trials=0)
    with pytest.raises(ValueError, match="carrying task needs"):
        tandem.evaluate(scenario=BOXES, policy=tandem.load_policy("models/locomotion.mlp"), trials=1)
    with pytest.raises(TypeError, match="policy must be"):
        tandem.evaluate(scenario=BOXES, policy=3, trials=1)
    p = tandem.scripted_policy()
    with pytest.raises(ValueError, match=r"obs must have shape \(n, 313\)"):
        p.act(np.zeros((2, 7), np.float32))


def test_envs_beyond_the_memory_raise_before_any_is_built():
    # The memory is counted up front (env/memory_budget.h): 65536 envs need ~60 GiB; the interpreter survives.
    import os
    free_kib = int(next(l.split()[1] for l in open("/proc/meminfo") if l.startswith("MemAvailable:")))
    if free_kib > 50_000_000:
        pytest.skip("65536 envs may fit this machine")
    with pytest.raises(ValueError, match=r"VecEnv\(num_envs=65536\) needs about .* GiB"):
        tandem.VecEnv(config=MINI, num_envs=65536)
    with pytest.raises(ValueError, match=r"duration must be in \[1, 1800\] s, got 1e-09"):
        tandem.evaluate(scenario=BOXES, policy="scripted", trials=1, duration=1e-9)
    assert os.getpid() > 0


def test_hostile_paths_raise_at_once(tmp_path):
    # FIFOs are refused before they are opened (nothing blocks), links that loop and names over 255 bytes are
    # named, devices are not read: every one a ValueError naming the path, within the test's time.
    import os
    import time
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    loop = tmp_path / "loop.pt"
    loop.symlink_to("loop.pt")
    zero = tmp_path / "zero.mlp"
    zero.symlink_to("/dev/zero")
    long_name = str(tmp_path / ("n" * 300 + ".yaml"))
    t0 = time.monotonic()
    with pytest.raises(ValueError, match="fifo.yaml': is a FIFO"):
        tandem.load_policy(str(fifo))
    with pytest.raises(ValueError, match="fifo.yaml': is a FIFO"):
        tandem.VecEnv(config=MINI, scenario=str(fifo))
    with pytest.raises(ValueError, match="fifo.yaml': is a FIFO"):
        tandem.VecEnv(config=str(fifo))
    with pytest.raises(ValueError, match="loop.pt': is a symbolic link loop"):
        tandem.load_policy(str(loop))
    with pytest.raises(ValueError, match="zero.mlp': is a character device"):
        tandem.load_policy(str(zero))
    with pytest.raises(ValueError, match="name is too long"):
        tandem.VecEnv(config=MINI, scenario=long_name)
    with pytest.raises(ValueError, match="fifo.yaml': is a FIFO"):
        tandem.evaluate(scenario=str(fifo), policy="scripted", trials=1)
    assert time.monotonic() - t0 < 10


def test_text_that_is_not_utf8_is_named(tmp_path):
    scenario = tmp_path / "latin1.yaml"
    text = pathlib.Path(BOXES).read_bytes()
    scenario.write_bytes(re.sub(rb"\nname: [^\n]*", b'\nname: "ab\xe9\xff"', text, count=1))
    with pytest.raises(ValueError, match=r"name must be UTF-8 text, got byte 0xE9 at offset 2 in 'ab\\xE9\\xFF'"):
        tandem.VecEnv(config=MINI, scenario=str(scenario))


def test_a_failed_vec_env_is_inert_not_a_crash():
    # An env whose constructor raised (kept alive by a traceback, a debugger or __new__) has no C++ side:
    # repr() says so and every method raises instead of reading uninitialised memory.
    try:
        tandem.VecEnv(config=MINI, scenario="configs/scenarios/missing.yaml")
    except ValueError as e:
        tb = e.__traceback__
        while tb.tb_next:
            tb = tb.tb_next
        env = tb.tb_frame.f_locals.get("self")
    assert repr(env) == "tandem.VecEnv(not constructed)"
    bare = tandem.VecEnv.__new__(tandem.VecEnv)
    assert repr(bare) == "tandem.VecEnv(not constructed)"
    for attempt in (lambda: bare.num_envs, lambda: bare.reset(), lambda: bare.step(np.zeros((1, 6), np.float32)),
                    lambda: bare.set_levels([0]), lambda: bare.full_body, lambda: bare.observations):
        with pytest.raises(ValueError, match="not constructed"):
            attempt()
