"""Reasoner backends of the NeSy task planner and the embedded reasoner's parts.

- ``protocol``: the ``Reasoner`` protocol and its answer models (``Verification``, ``RoomLabel``).
- ``embedded``: the default offline reasoner (symbolic parse + MiniLM grounding + symbolic replan).
- ``instruction``, ``knowledge``, ``symbolic``, ``text``: its parser, KB, replan rules, text utils.
- ``embeddings``: the offline MiniLM wrapper (and a hashing test double).
- ``fake``: ``ScriptedReasoner``, a scripted test double.

Importing this package loads no model; ``EmbeddedReasoner()`` does (seconds, once per process).
"""
