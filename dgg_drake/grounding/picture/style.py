"""How a grounding graph picture looks: fonts, sizes [pt] and colours (face, edge)."""

from __future__ import annotations

from dgg_drake.grounding.dgg import MIN_PHRASE_PROBABILITY

# Sizes [pt].
_FONT_FAMILY = "DejaVu Sans"  # ships with matplotlib, so measured widths match the drawing
# What text asks for: DejaVu Sans (what Agg measured and draws), and in an SVG shown where it is
# not installed, the browser's sans-serif rather than its default serif.
_FONT_FAMILIES = [_FONT_FAMILY, "sans-serif"]
_MAIN_SIZE = 9.0
_SMALL_SIZE = 7.5
_TITLE_SIZE = 11.0
_LINE_SPACING = 1.3
_PAD = 4.5
_WRAP_CHARS = 26
_MAX_GROUNDING_LINES = 4
_MAX_PHRASE_LINES = 6  # a 60-word fragment still gives a box of sensible size
_MAX_TITLE_LINES = 3
_FACTOR_SIDE = 7.0
_PHI_RADIUS = 10.0
_E_RADIUS = 10.0
_ARM = 14.0  # factor centre to the lambda box and the phi circle (and the H box)
_GAMMA_CLEARANCE = 7.0  # gamma box above the taller of the lambda box and the phi circle
_LEGEND_MIN_WIDTH = 420.0
_SIBLING_GAP = 18.0
_ROW_GAP = 34.0
_MARGIN = 12.0

# Colours per node kind (fill, edge).
_PHRASE_COLOURS = ("#fff3c4", "#a07800")
_UNGROUNDED_COLOURS = ("#eeeeee", "#999999")
_GROUNDING_COLOURS = ("#dbe8ff", "#1f4fbf")
_PHI_TRUE_COLOURS = ("#d6f5d6", "#237a23")
_PHI_WEAK_COLOURS = ("#ffd6d6", "#b22222")
_H_COLOURS = ("#ffe2c2", "#c05a00")
_E_COLOURS = ("#e6e6e6", "#555555")
_EDGE_COLOUR = "#555555"
_MUTED = "#666666"
_WEAK_PROBABILITY = MIN_PHRASE_PROBABILITY  # phi is drawn red below this p(phi = true)

_SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
