"""Corrective Memory: the human-editable Markdown store of persistent corrections."""
