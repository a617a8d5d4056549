"""The synthetic training corpus: random table-top scenes, compositional commands, true groundings, H.

As in the paper (Sec. V-A), every sample is a natural-language command, a random environment E with
a random robot state, the true grounding of every phrase and the cost parameters H, which the data
generation program sets by hand-written rules (with random variation). Commands are built
compositionally from the frame of what is meant (command, object description, destination,
modifiers) and realised with synonyms and paraphrases; the paper's example commands are among the
forms. Every token of a generated command records the phrase kind it belongs to and its true
grounding, so the parser's tree can be labelled node by node (`label_tree`).

The package: `scenes.py` draws random tables (half of them cluttered: 8-20 blocks in few colours,
colour alone never identifying one), `referring.py` writes the noun phrases that single out an
object (colour, category, selectors against any anchor and side, ordinals to the fifth, relative
clauses, negated relations, table regions, the table seen as a picture, sizes, groups),
`writer.py` the sentence forms around them (pick, place, move, ..., answers in a conversation),
`noise.py` fillers, politeness and typos, `labels.py` the node labels and correspondence flipping.

`CorpusGenerator(seed).samples(n)` is deterministic for a seed. Held-out synonyms
(lexicon.HELD_OUT_WORDS) and held-out sentence forms (`HELD_OUT_FORMS`) appear only when
`held_out=True`, so the held-out test is honest.

The paper's correspondence flipping (true groundings with phi = true, wrong ones with phi = false)
is `flip_correspondences`, used when the factor model's training rows are built.
"""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding.corpus.labels import flip_correspondences, label_tree
from dgg_drake.grounding.corpus.samples import HELD_OUT_FORMS, OBJECT_SIZES, ClauseTruth, Sample
from dgg_drake.grounding.corpus.scenes import random_scene
from dgg_drake.grounding.corpus.writer import CommandWriter

SAMPLES_PER_SCENE = 3
"""Commands written about each random table (the table is the costly part of a sample)."""
EXCLUDED_TEXTS = frozenset({"pick up one of the red objects"})
"""Commands the corpus never writes: the paper's Table I command is measured on, never trained on."""

__all__ = [
    "EXCLUDED_TEXTS",
    "HELD_OUT_FORMS",
    "OBJECT_SIZES",
    "ClauseTruth",
    "CorpusGenerator",
    "Sample",
    "flip_correspondences",
    "label_tree",
]


class CorpusGenerator:
    """Random scenes and commands.

    Args:
        seed: Random seed; the same seed gives the same samples.
        held_out: If True, generate the held-out test distribution: held-out synonyms are used in
            about half the commands and the held-out sentence forms often; else neither ever.
        max_objects: Largest number of objects on the table (besides the table itself).
    """

    def __init__(self, seed: int = 0, held_out: bool = False, max_objects: int = 20):
        if max_objects < 2:
            raise ValueError(f"max_objects must be >= 2, got {max_objects}")
        self.seed = int(seed)
        self.held_out = bool(held_out)
        self.max_objects = int(max_objects)

    def samples(self, count: int, progress: bool = False) -> list[Sample]:
        """`count` samples (deterministic for the seed); a tqdm bar if `progress`."""
        if count < 0:
            raise ValueError(f"sample count must be >= 0, got {count}")
        rng = np.random.default_rng(self.seed)
        out: list[Sample] = []
        bar = None
        if progress:
            from tqdm import tqdm  # noqa: PLC0415 -- only for the progress bar

            bar = tqdm(total=count, desc="corpus", unit="sample")
        while len(out) < count:
            batch = self._from_one_scene(rng, min(SAMPLES_PER_SCENE, count - len(out)))
            out.extend(batch)
            if bar is not None:
                bar.update(len(batch))
        if bar is not None:
            bar.close()
        return out

    # -- one scene ------------------------------------------------------------------------------
    def _from_one_scene(self, rng: np.random.Generator, wanted: int) -> list[Sample]:
        """Up to `wanted` commands about one random table (at least one: a new table is drawn
        until a command fits)."""
        for _attempt in range(50):
            world = random_scene(rng, self.max_objects)
            batch = []
            # Several forms per table: a draw that fails (a description that would not single
            # out its object) is retried on the same table.
            for _form in range(3 * wanted):
                sample = CommandWriter(rng, world, self.held_out).write()
                if sample is not None and sample.text not in EXCLUDED_TEXTS:
                    batch.append(sample)
                    if len(batch) == wanted:
                        break
            if batch:
                return batch
        raise RuntimeError("corpus generator could not write a command in 50 tries")  # internal invariant
