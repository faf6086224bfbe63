"""Active-perception directive passes: AST -> AST."""
