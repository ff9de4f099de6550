"""Write a one-hour scenario: the paper drive six times over (for the runner throughput)."""

import json
import sys

from twinalign import scenario

doc = json.loads(scenario.preset_text("paper"))
doc["name"] = "paper-hour"
doc["segments"] = doc["segments"] * 6
json.dump(doc, open(sys.argv[1], "w"), indent=1)
