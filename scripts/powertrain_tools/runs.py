"""Many runs of one FMU, cached, on a Dask cluster or on this machine's cores: what the design
studies share.

A run is a dict: "set" (name = value, enumerations by item name), "duration" (one doStep for the
whole run) and "outputs" (Real variables read at the end). Results are cached in a folder, one
JSON file per run keyed by the FMU's GUID and every field of the run, so a re-run only computes
what changed. The workers need no checkout: the FMU's bytes and the helpers reach them through
Dask, and each worker process unpacks the FMU once and keeps one instance, reset between runs
(fmi2Reset), as an importer may. Without a scheduler the runs go to a pool of forked worker
processes on this machine instead of a local Dask cluster: the same functions, without the
cluster's start and stop (1.4 s of a 5 s study) and its per-task messages.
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
        from .fmu import Slave  # on a Dask worker, from the zip that compute() uploads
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

_local = {}

def _local_init(fmu_name, fmu_bytes):
    _local.update(name=fmu_name, data=fmu_bytes)

def _local_batch(item):
    k, batch = item
    return k, simulate_batch(_local["name"], _local["data"], batch)

def _on_this_machine(fmu, batches, workers):
    """(index, results) of each batch of runs on `workers` forked processes, as they finish."""
    import multiprocessing
    pool = multiprocessing.get_context("fork").Pool(workers, _local_init, (fmu.stem, fmu.read_bytes()))
    with pool:
        yield from pool.imap_unordered(_local_batch, list(enumerate(batches)))

def _package_zip():
    """This package as a zip for Dask's upload_file, which puts a zip on the workers' sys.path:
    the workers then import `powertrain_tools.runs` and `.fmu` without a checkout."""
    import tempfile
    import zipfile
    path = Path(tempfile.mkdtemp(prefix="powertrain-tools-")) / "powertrain_tools.zip"
    with zipfile.ZipFile(path, "w") as z:
        for f in HERE.glob("*.py"):
            z.write(f, f"powertrain_tools/{f.name}")
    return path

def guid(fmu):
    from fmpy import read_model_description
    return read_model_description(str(fmu)).guid

def key(fmu_guid, run):
    return hashlib.sha256((fmu_guid + json.dumps(run, sort_keys=True)).encode()).hexdigest()[:32]

def compute(tasks, fmu, cache, scheduler=None, workers=2, label="study"):
    """Results of `tasks`, a list of (name, run), from the cache or computed by `workers`
    processes on this machine, or on the Dask cluster whose scheduler is at `scheduler`, with a
    progress bar."""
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
    if not todo:
        return results
    from tqdm import tqdm
    batches = [todo[k:k + 8] for k in range(0, len(todo), 8)]

    def book(batch, batch_results, bar):
        for (name, _, path), result in zip(batch, batch_results):
            results[name] = result
            path.write_text(json.dumps(result))
        bar.update(len(batch))

    with tqdm(total=len(todo), unit="run", mininterval=1.0) as bar:
        if not scheduler:
            runs = [[r for _, r, _ in b] for b in batches]
            for k, batch_results in _on_this_machine(fmu, runs, workers):
                book(batches[k], batch_results, bar)
            return results
        import logging
        from dask.distributed import Client, as_completed
        logging.getLogger("distributed").setLevel(logging.ERROR)
        with Client(scheduler) as client:
            client.upload_file(str(_package_zip()))
            fmu_bytes = client.scatter(fmu.read_bytes(), broadcast=True)
            futures = {client.submit(simulate_batch, fmu.stem, fmu_bytes, [r for _, r, _ in b], pure=False): b
                       for b in batches}
            for fut in as_completed(futures):
                book(futures[fut], fut.result(), bar)
    return results
