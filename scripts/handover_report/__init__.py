"""The report of a results folder (scripts/report.py): episodes, bootstrap intervals, the paper's numbers,
figures and tables."""
