"""The paper's evaluation suites: their tasks, and (later) runs, results and tables."""
