"""The error of a bad config."""

from __future__ import annotations


class ConfigError(ValueError):
    """A config value that is not allowed; the message names key, value and what is allowed."""
