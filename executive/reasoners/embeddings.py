"""The reasoner's former embedding names, kept as a thin adapter over :mod:`skills.embeddings`.

The project has one text-embedding wrapper, ``skills.embeddings`` (the simulated detector in
``sim/`` uses it and may not import ``executive/``), so the detector and the reasoner share one
MiniLM per process through ``skills.embeddings.shared_embedder()``. New code imports that module
directly; these names only keep older imports working:

- ``shared_embedder``, ``cosine``, ``Vectors``, ``minilm_model_path``, ``Embedder`` (the protocol):
  the ``skills.embeddings`` objects themselves.
- ``EmbeddingUnavailableError``: ``skills.embeddings.EmbeddingUnavailable``.
- ``MODEL_ID``: ``skills.embeddings.MINILM_ID``.
- ``hashing_embedder(dim)``: a ``skills.embeddings.HashingEmbedder`` (a test double, no model).

Embedders have ``embed``/``embed_bank`` (the former ``encode``/``encode_bank``).
"""

from __future__ import annotations

from skills.embeddings import (
    MINILM_DIM,
    MINILM_ID,
    Embedder,
    EmbeddingUnavailable,
    HashingEmbedder,
    Vectors,
    cosine,
    minilm_model_path,
    shared_embedder,
)

EmbeddingUnavailableError = EmbeddingUnavailable
MODEL_ID = MINILM_ID

__all__ = [
    "MODEL_ID",
    "Embedder",
    "EmbeddingUnavailableError",
    "Vectors",
    "cosine",
    "hashing_embedder",
    "minilm_model_path",
    "shared_embedder",
]


def hashing_embedder(dim: int = MINILM_DIM) -> HashingEmbedder:
    """A ``HashingEmbedder`` of ``dim`` (count) buckets: hashed character n-grams, for tests without torch."""
    return HashingEmbedder(dim)
