"""Small automata the tests of the module share, as dicts in the JSON file form."""

# An observation problem small enough to read: G does a then b; K (the supervisor)
# allows b only after a, which an observer of b alone cannot tell.
OBSERVED_PLANT = {"name": "G", "events": [{"name": "a", "controllable": False},
                                          {"name": "b", "controllable": True}],
                  "states": ["0", "1", "2"], "initial": "0", "marked": ["0", "1", "2"],
                  "transitions": [["0", "a", "1"], ["0", "b", "2"], ["1", "b", "2"]]}
OBSERVED_SUPERVISOR = {"name": "K", "events": [{"name": "a", "controllable": False},
                                               {"name": "b", "controllable": True,
                                                "observable": True}],
                       "states": ["0", "1", "2"], "initial": "0", "marked": ["0", "1", "2"],
                       "transitions": [["0", "a", "1"], ["1", "b", "2"]]}


def sequence(name, first, second):
    return {"name": name, "events": [first, second], "states": ["0", "1", "2"],
            "initial": "0", "marked": ["2"],
            "transitions": [["0", first, "1"], ["1", second, "2"]]}


# A does a then b, B b then a: together they block at once; C is innocent.
CONFLICTING = [sequence("A", "a", "b"), sequence("B", "b", "a"),
               {"name": "C", "events": ["c"], "states": ["0"], "initial": "0",
                "marked": ["0"], "transitions": [["0", "c", "0"]]}]
