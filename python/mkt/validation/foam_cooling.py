"""0-D OpenFOAM cooling runs (not implemented yet: no records, nothing run)."""


def load_records() -> list:
    return []


def run_all(progress: bool = True) -> list:
    return []
