"""Durations written for people, one rule for the report and its figures (and tideplan's logs,
core/clock.cpp format_duration): to the nearest minute, halves up, so that 7190 s is 2 h 00 min,
never 1 h 60 min."""
import math


def hours_minutes(seconds):
    """(hours, minutes) of a duration in seconds, rounded to the nearest minute."""
    return divmod(math.floor(float(seconds) / 60 + 0.5), 60)
