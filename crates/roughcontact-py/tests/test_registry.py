"""The package has exactly the registered commands' functions (roughcontact::registry): a
command the library registers for Python and the package lacks fails, and so does a public
function that is neither a registered command's nor one of the package's own helpers."""

import roughcontact as rc
from roughcontact import _roughcontact

# the package's own: result types, warnings, and the element-wise correlations and
# statistics that run no command
HELPERS = {
    "ConvergenceError",
    "RangeWarning",
    "Result",
    "Table",
    "sobol_indices",
    "max_pressure_ratio",
    "macrocontact_radius_ratio",
    "improved_max_pressure_ratio",
    "improved_macrocontact_radius_ratio",
}


def registered():
    return [f for c in _roughcontact._commands() for f in c["python"]]


def test_every_registered_function_is_in_the_package_with_its_docs():
    names = registered()
    assert names, "the registry names Python functions"
    for name in names:
        f = getattr(rc, name, None)
        assert callable(f), f"{name}: registered, not in the package"
        assert name in rc.__all__, name
        assert f.__doc__ and f.__doc__.strip(), f"{name}: no docstring"


def test_every_public_function_is_a_registered_commands_or_a_helper():
    assert set(rc.__all__) == set(registered()) | HELPERS


def test_the_schemas_are_the_registered_outputs():
    import json

    schemas = json.loads(_roughcontact._schemas())
    outputs = [t for c in _roughcontact._commands() for t in c["outputs"]]
    assert list(schemas) == outputs
    # the front ends' own tools run only in the command line
    assert all(not c["python"] for c in _roughcontact._commands() if c["cli_only"])
