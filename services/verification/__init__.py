"""Verification: a prompt and fresh images in, YES / NO / UNKNOWN and one sentence out."""
