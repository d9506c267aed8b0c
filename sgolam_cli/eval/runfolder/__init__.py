"""The run folder: its files and their format (run.json, results.jsonl, the tables), its schema and the verify stamp."""
