"""The validation report (docs/validation.md): runs and reference values (runs), a run folder
into a digest (digest, reference_runs), the archive of digests (archive), the linear theory of
the case files (theory), the tables (cells, tables, theory_tables), the figures (figures) and
the command line (main)."""
