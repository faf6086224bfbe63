"""Click commands, one module each; ``apxform.cli`` assembles them lazily."""
