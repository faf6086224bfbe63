# pre-commit hooks for agent repositories (https://pre-commit.com).
#
# In your repo's .pre-commit-config.yaml:
#
#   - repo: https://github.com/<owner>/apxform
#     rev: v0.1.0
#     hooks:
#       - id: apxform-check
#         args: [--approach, "3", --out-dir, build]
#
# apxform-check fails the commit when a rewritten file in --out-dir is stale
# (exit 1) or a source has an error (exit 2); apxform-write regenerates them.
- id: apxform-check
  name: apxform (rewritten agents are up to date)
  description: Exit 1 if an apxform output would change; pass --approach N and --out-dir DIR.
  entry: apxform --check
  language: python
  files: \.asl$
  require_serial: true
- id: apxform-write
  name: apxform (rewrite agents)
  description: Rewrite the staged agent sources into --out-dir DIR.
  entry: apxform
  language: python
  files: \.asl$
  require_serial: true
