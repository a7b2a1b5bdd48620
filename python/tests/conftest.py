"""Shared fixtures of the binding tests: tango must be importable (PYTHONPATH=<build>/python)."""
import pytest


@pytest.fixture
def tmp(tmp_path):
    return tmp_path
