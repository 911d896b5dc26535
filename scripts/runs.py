"""Many runs of one FMU on Dask, cached: what the design studies share.

A run is a dict: "set" (name = value, enumerations by item name), "duration" (one doStep for the
whole run) and "outputs" (Real variables read at the end). Results are cached in a folder, one
JSON file per run keyed by the FMU's GUID and every field of the run, so a re-run only computes
what changed. The workers need no checkout: the FMU's bytes and the helpers reach them through
Dask, and each worker process unpacks the FMU once and keeps one instance, reset between runs
(fmi2Reset), as an importer may.
"""
import hashlib
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
_slaves = {}

def simulate(fmu_name, fmu_bytes, run):
    """One run in a worker."""
    if fmu_name not in _slaves:
        import tempfile
        from fmu import Slave  # shipped to every worker with client.upload_file
        path = Path(tempfile.mkdtemp(prefix="study-fmu-")) / f"{fmu_name}.fmu"
        path.write_bytes(fmu_bytes)
        _slaves[fmu_name] = Slave(path, instance_name="study")
    else:
        _slaves[fmu_name].reset()
    s = _slaves[fmu_name]
    s.initialize(run["set"])
    s.do_step(0.0, run["duration"])
    result = dict(zip(run["outputs"], s.get(*run["outputs"]) if len(run["outputs"]) > 1 else [s.get(*run["outputs"])]))
    s.terminate()
    return result

def simulate_batch(fmu_name, fmu_bytes, batch):
    """Several runs in one Dask task: a task costs the scheduler far more than one of these runs."""
    return [simulate(fmu_name, fmu_bytes, run) for run in batch]

def guid(fmu):
    from fmpy import read_model_description
    return read_model_description(str(fmu)).guid

def key(fmu_guid, run):
    return hashlib.sha256((fmu_guid + json.dumps(run, sort_keys=True)).encode()).hexdigest()[:32]

def compute(tasks, fmu, cache, scheduler=None, workers=2, label="study"):
    """Results of `tasks`, a list of (name, run), from the cache or computed on Dask (a local
    cluster of `workers` processes, or the scheduler at `scheduler`), with a progress bar."""
    fmu, cache = Path(fmu), Path(cache)
    cache.mkdir(parents=True, exist_ok=True)
    fmu_guid = guid(fmu)
    results, todo = {}, []
    for name, run in tasks:
        path = cache / f"{key(fmu_guid, run)}.json"
        if path.exists():
            results[name] = json.loads(path.read_text())
        else:
            todo.append((name, run, path))
    print(f"{label}: {len(tasks)} runs, {len(tasks) - len(todo)} from the cache, {len(todo)} to compute")
    if todo:
        import contextlib
        import logging
        from dask.distributed import Client, LocalCluster, as_completed
        from tqdm import tqdm
        logging.getLogger("distributed").setLevel(logging.ERROR)
        with contextlib.ExitStack() as stack:
            if scheduler:
                client = stack.enter_context(Client(scheduler))
            else:
                cluster = stack.enter_context(LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                                           dashboard_address=None, silence_logs=logging.ERROR))
                client = stack.enter_context(Client(cluster))
            for helper in ("fmu.py", "runs.py"):
                client.upload_file(str(HERE / helper))
            fmu_bytes = client.scatter(fmu.read_bytes(), broadcast=True)
            batches = [todo[k:k + 8] for k in range(0, len(todo), 8)]
            futures = {client.submit(simulate_batch, fmu.stem, fmu_bytes, [r for _, r, _ in b], pure=False): b
                       for b in batches}
            with tqdm(total=len(todo), unit="run", mininterval=1.0) as bar:
                for fut in as_completed(futures):
                    for (name, _, path), result in zip(futures[fut], fut.result()):
                        results[name] = result
                        path.write_text(json.dumps(result))
                    bar.update(len(futures[fut]))
    return results
