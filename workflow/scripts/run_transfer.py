"""One case of a transfer study: run fsci-transfer and wrap what it reports
into results/<study>/<case>/metrics.json with a stability verdict.

A failing tool does not fail the job: the case is recorded as unstable with
the reason (exit code and the tail of stderr), so one bad case never stops
the sweep and the report shows it.
"""

import json
import math
import os
import subprocess
import time
from pathlib import Path

# Keys of the tool's JSON that must be finite numbers for a case to count.
# fsci-transfer writes a NaN or an undefined value (no covered dof) as null.
FINITE_KEYS = (
    "l2_error", "relative_l2_error", "round_trip_l2_error", "conservation_defect",
    "partition_of_unity_defect",
)
STDERR_TAIL_CHARACTERS = 1500


def build_command(
    tool: str, source: str, target: str, direction: str, field: str,
    threads: int, repeat: int, output: str, fields: str | None,
) -> list[str]:
    command = [
        tool, "--source", source, "--target", target, "--direction", direction,
        "--field", field, "--threads", str(threads), "--repeat", str(repeat),
        "--output", output,
    ]
    if fields is not None:
        command += ["--fields", fields]
    return command


def tail(text: str, characters: int = STDERR_TAIL_CHARACTERS) -> str:
    text = text.strip()
    return text if len(text) <= characters else "..." + text[-characters:]


def stability_verdict(tool_metrics: dict, max_conservation_defect: float) -> tuple[bool, str]:
    """(stable, reason) for the JSON of a tool run that exited 0."""
    for key in FINITE_KEYS:
        if key not in tool_metrics:
            return False, f"tool output has no '{key}'"
        value = tool_metrics[key]
        if value is None:
            return False, f"{key} is null (NaN or undefined in the tool)"
        if not isinstance(value, (int, float)) or isinstance(value, bool):
            return False, f"{key} is not a number: {value!r}"
        if not math.isfinite(value):
            return False, f"{key} is {value}"
    defect = tool_metrics["conservation_defect"]
    if defect > max_conservation_defect:
        return False, (
            f"conservation_defect {defect:.3e} exceeds {max_conservation_defect:.1e}"
        )
    return True, "all errors finite, conservation within tolerance"


def finite_or_none(value):
    """Strict JSON has no NaN/inf: they are written as null (the verdict's
    reason keeps the value)."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {key: finite_or_none(item) for key, item in value.items()}
    if isinstance(value, list):
        return [finite_or_none(item) for item in value]
    return value


def wrap_metrics(
    tool_metrics: dict | None, failure: str | None, study: str, parameters: dict,
    wall_seconds: float, command: list[str], max_conservation_defect: float,
) -> dict:
    """The case's metrics.json: the tool's keys, the case and its study
    parameters, the wall time of the whole run, and the verdict."""
    if failure is not None:
        stable, reason = False, failure
    else:
        stable, reason = stability_verdict(tool_metrics, max_conservation_defect)
    wrapped = dict(tool_metrics or {})
    wrapped.update({
        "study": study,
        "case": parameters["case"],
        "parameters": parameters,
        "wall_seconds": wall_seconds,
        "command": command,
        "stable": stable,
        "reason": reason,
    })
    return finite_or_none(wrapped)


def run_tool(command: list[str], threads: int, timeout: float, log) -> tuple[dict | None, str | None, float]:
    """Runs the tool; returns (its JSON, failure reason or None, wall seconds)."""
    output = Path(command[command.index("--output") + 1])
    output.unlink(missing_ok=True)
    environment = dict(os.environ, OMP_NUM_THREADS=str(threads))
    print("command:", " ".join(command), file=log, flush=True)
    start = time.perf_counter()
    try:
        completed = subprocess.run(
            command, env=environment, capture_output=True, text=True, timeout=timeout, check=False,
        )
    except FileNotFoundError:
        return None, f"tool not found: {command[0]} (build it, or set tools.fsci_transfer)", 0.0
    except PermissionError:
        return None, f"tool is not executable: {command[0]}", 0.0
    except subprocess.TimeoutExpired as expired:
        stderr = expired.stderr.decode() if isinstance(expired.stderr, bytes) else (expired.stderr or "")
        print(stderr, file=log)
        return None, f"timed out after {timeout:g} s: {tail(stderr)}", time.perf_counter() - start
    wall_seconds = time.perf_counter() - start
    print("stdout:\n" + completed.stdout, file=log)
    print("stderr:\n" + completed.stderr, file=log)
    print(f"exit code {completed.returncode}, {wall_seconds:.3f} s", file=log, flush=True)
    if completed.returncode != 0:
        return None, f"exit code {completed.returncode}: {tail(completed.stderr)}", wall_seconds
    try:
        tool_metrics = json.loads(output.read_text())
    except FileNotFoundError:
        return None, f"exit code 0 but no {output} written", wall_seconds
    except json.JSONDecodeError as error:
        return None, f"{output} is not valid JSON: {error}", wall_seconds
    if not isinstance(tool_metrics, dict):
        return None, f"{output} holds no JSON object", wall_seconds
    return tool_metrics, None, wall_seconds


def run_case(
    tool: str, source: str, target: str, parameters: dict, study: str, case_dir: Path,
    threads: int, timeout: float, max_conservation_defect: float, log,
) -> dict:
    case_dir.mkdir(parents=True, exist_ok=True)
    fields = case_dir / "fields.h5"
    # Stale fields of an earlier run must not pass for this run's.
    for stale in (fields, fields.with_suffix(".xdmf")):
        stale.unlink(missing_ok=True)
    command = build_command(
        tool, source, target, parameters["direction"], parameters["field"], threads,
        parameters["repeat"], str(case_dir / "tool_metrics.json"), str(fields),
    )
    tool_metrics, failure, wall_seconds = run_tool(command, threads, timeout, log)
    metrics = wrap_metrics(
        tool_metrics, failure, study, parameters, wall_seconds, command, max_conservation_defect,
    )
    metrics["fields"] = {
        "h5": str(fields) if fields.exists() else None,
        "xdmf": str(fields.with_suffix(".xdmf")) if fields.with_suffix(".xdmf").exists() else None,
    }
    return metrics


def main(snakemake) -> None:
    output = Path(snakemake.output.metrics)
    with open(snakemake.log[0], "w") as log:
        metrics = run_case(
            tool=snakemake.params.tool,
            source=snakemake.input.source,
            target=snakemake.input.target,
            parameters=snakemake.params.parameters,
            study=snakemake.wildcards.study,
            case_dir=output.parent,
            threads=snakemake.threads,
            timeout=snakemake.params.timeout,
            max_conservation_defect=snakemake.params.max_conservation_defect,
            log=log,
        )
        print(f"stable: {metrics['stable']} ({metrics['reason']})", file=log)
    output.write_text(json.dumps(metrics, indent=2, allow_nan=False) + "\n")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821 (injected by Snakemake's script: directive)
