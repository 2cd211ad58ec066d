"""Correction parsing: an operator's sentence to a structured, persistent or one-shot fix."""
