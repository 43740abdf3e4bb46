"""MuJoCo's humanoid with PD servos, timed like `mnet bench`: the speed anchor of `npm run bench`.

    python mujoco_humanoid.py MODEL.xml --seconds 10 --runs 5 [--hz 1200] [--warmup 1]

Each run starts from the model's initial pose (standing) with every servo holding it
(ctrl = 0), steps `--warmup` sim seconds, then times `--seconds` sim seconds of a plain
Python loop over mujoco.mj_step on one thread. Prints one JSON object: steps per second
(median of the runs) and what the body did (it has no balance controller: it falls).
"""

import argparse
import json
import platform
import statistics
import time

import mujoco


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("model")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--hz", type=float, default=1200.0)
    ap.add_argument("--warmup", type=float, default=1.0)
    a = ap.parse_args()

    m = mujoco.MjModel.from_xml_path(a.model)
    m.opt.timestep = 1.0 / a.hz
    d = mujoco.MjData(m)
    warmup, timed = round(a.warmup * a.hz), max(1, round(a.seconds * a.hz))
    step = mujoco.mj_step
    rates, contacts, heights = [], [], []
    for _ in range(max(1, a.runs)):
        mujoco.mj_resetData(m, d)
        d.ctrl[:] = 0.0
        for _ in range(warmup):
            step(m, d)
        t0 = time.perf_counter()
        for _ in range(timed):
            step(m, d)
        rates.append(timed / (time.perf_counter() - t0))
        contacts.append(d.ncon)
        heights.append(float(d.qpos[2]))
    bad = [w.number for w in d.warning]
    print(
        json.dumps(
            {
                "benchmark": "mujoco-humanoid",
                "mujoco": mujoco.__version__,
                "python": platform.python_version(),
                "physics_hz": a.hz,
                "integrator": mujoco.mjtIntegrator(m.opt.integrator).name.removeprefix("mjINT_").lower(),
                "actuators": m.nu,
                "runs": len(rates),
                "sim_seconds_per_run": a.seconds,
                "warmup_seconds": a.warmup,
                "steps_per_second": statistics.median(rates),
                "steps_per_second_runs": sorted(rates),
                "real_time_factor": statistics.median(rates) / a.hz,
                # where the body ended (torso height, m) and its contacts then: it falls
                # after about 2 s without a balance controller, so most of a run times a
                # body lying on the floor
                "torso_height_end_m": statistics.median(heights),
                "contacts_end": statistics.median(contacts),
                "warnings": sum(bad),
            }
        )
    )


if __name__ == "__main__":
    main()
