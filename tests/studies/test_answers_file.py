"""Answers files for scripted participants: every bad entry is refused, with its line, up front."""

from __future__ import annotations

import json

import pytest

from hltl.studies.model import StudyError
from hltl.studies.runner import load_script

from tests.studies.conftest import script_for


def _problems(study, text: str) -> list[str]:
    with pytest.raises(StudyError) as info:
        load_script(text, study, filename="a.json")
    return [d.render().split("\n")[0] for d in info.value.diagnostics]


def test_seconds_must_be_present_finite_and_spelt_right(study):
    text = ('{\n'
            '  "task1": {"answer": "standard", "seconds": NaN},\n'
            '  "task2": {"answer": "standard", "seconds": Infinity},\n'
            '  "task3": {"answer": "standard"},\n'
            '  "task4": {"answer": "standard", "secs": 3},\n'
            '  "task5": {"answer": 7, "seconds": 1e999}\n'
            '}\n')
    assert _problems(study, text) == [
        "a.json:2:46: error: task1.seconds: must be a finite number >= 0, not NaN",
        "a.json:3:46: error: task2.seconds: must be a finite number >= 0, not Infinity",
        "a.json:4:12: error: task3: missing key 'seconds'",
        "a.json:5:12: error: task4: missing key 'seconds'",
        "a.json:5:35: error: task4: unknown key 'secs' (did you mean 'seconds'?); "
        "expected one of: answer, seconds",
        "a.json:6:23: error: task5.answer: a preference answer is 'standard' or 'hierarchical', not 7",
        "a.json:6:37: error: task5.seconds: must be a finite number >= 0, not Infinity",
    ]


def test_an_unknown_item_id_and_a_wrong_entry_are_reported_together_at_their_places(study):
    text = '{\n  "taks1": {"answer": "standard", "seconds": 2},\n  "task2": [1, 2]\n}\n'
    assert _problems(study, text) == [
        "a.json:2:3: error: unknown item id 'taks1' (did you mean 'task1'?)",
        'a.json:3:12: error: task2: must be {"answer": ..., "seconds": ...}, not [1, 2]']


def test_a_problem_in_an_entry_whose_id_is_written_again_elsewhere_has_its_own_line(study):
    text = '{"task1": {"answer": "standard", "seconds": -1}, "x": {"task1": 1}}'
    assert _problems(study, text)[0] == "a.json:1:45: error: task1.seconds: must be a finite number >= 0, not -1"


def test_a_tab_indented_file_keeps_its_columns(study):
    text = '{\n\t"task1": {"answer": "standard", "sekonds": 2}\n}\n'
    assert _problems(study, text) == [
        "a.json:2:11: error: task1: missing key 'seconds'",
        "a.json:2:34: error: task1: unknown key 'sekonds' (did you mean 'seconds'?); "
        "expected one of: answer, seconds"]


def test_huge_numbers_and_strings_are_not_seconds(study):
    text = json.dumps({"task1": {"answer": "standard", "seconds": 10 ** 400},
                       "task2": {"answer": "standard", "seconds": "5"}})
    problems = _problems(study, text)
    assert "not 10000" in problems[0] and problems[0].endswith("...")
    assert problems[1].endswith('not "5"')


def test_a_good_file_keeps_answers_and_seconds(study):
    script = load_script(json.dumps(script_for(study, seconds=2)), study)
    assert script.answers["task1"] == ("hierarchical", 2.0) and len(script.answers) == len(study.items)


def test_an_item_or_key_given_twice_is_refused_at_its_second_spelling(study):
    text = ('{\n'
            '  "task1": {"answer": "standard", "seconds": 2},\n'
            '  "task2": {"answer": "standard", "answer": "hierarchical", "seconds": 2},\n'
            '  "task1": {"answer": "hierarchical", "seconds": 3}\n'
            '}\n')
    assert _problems(study, text) == [
        "a.json:3:35: error: 'answer' is given twice in one mapping (first on line 3); keep one"]
