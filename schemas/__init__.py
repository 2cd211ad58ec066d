"""Pydantic models of every message, request, reply and file format that crosses a process.

Every model that crosses a process boundary derives from :class:`Wire` (``extra="forbid"``), and
every bus message carries a :class:`Header`. Key expressions are built in :mod:`schemas.topics`.
"""
