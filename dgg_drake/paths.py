"""Where the project's data lives: the Fetch model, the scenarios, the shipped grounding model."""

from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
REPO_DIR = PACKAGE_DIR.parent
MODELS_DIR = REPO_DIR / "models"
FETCH_SDF = MODELS_DIR / "fetch" / "fetch.sdf"
SCENARIOS_DIR = REPO_DIR / "scenarios"
DEFAULT_SCENARIO = SCENARIOS_DIR / "put_cube_dont_put_on_laptop.yaml"
DEFAULT_GROUNDING_MODEL_DIR = PACKAGE_DIR / "grounding" / "default_model"
