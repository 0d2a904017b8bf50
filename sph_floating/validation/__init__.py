"""Reference solutions and error metrics used by the tests, the convergence command and scripts."""
