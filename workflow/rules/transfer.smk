# Cases and report of transfer studies.


rule transfer_case:
    """One projection by fsci-transfer. Never fails on a failing tool: metrics.json then says
    stable: false and why, and the report shows it."""
    input:
        unpack(transfer_case_inputs),
    output:
        metrics="results/{study}/{case}/metrics.json",
    wildcard_constraints:
        study=one_of(TRANSFER_STUDIES),
        case=TRANSFER_CASE_PATTERN,
    params:
        tool=config["tools"]["fsci_transfer"],
        parameters=transfer_case_parameters,
        timeout=config["limits"]["transfer_timeout_seconds"],
        max_conservation_defect=lambda wildcards: STUDIES[wildcards.study]["references"][
            "max_conservation_defect"
        ],
    log:
        "results/{study}/logs/cases/{case}.log",
    # The one place the thread count of a case lives: passed on as --threads.
    threads: config["threads"]["transfer"]
    resources:
        mem_mb=4000,
        runtime=30,
    script:
        "../scripts/run_transfer.py"


rule transfer_report:
    """report.html (plots embedded), summary.csv and the study-level metrics.json, from the
    cases' metrics.json files only."""
    input:
        metrics=transfer_study_metrics,
    output:
        html="results/{study}/report.html",
        csv="results/{study}/summary.csv",
        metrics="results/{study}/metrics.json",
    wildcard_constraints:
        study=one_of(TRANSFER_STUDIES),
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
    log:
        "results/{study}/logs/report.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/transfer_report.py"
