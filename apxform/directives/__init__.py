"""Active-perception directive passes: AST -> AST.

``rewrite(program, options)`` is the whole substitution; ``Options`` holds the
five options and the presets of approaches 1–5.
"""

from apxform.directives.options import InvalidOptions, Options, all_valid_options
from apxform.directives.posts import BarePosts, agent_bare_posts
from apxform.directives.rewrite import ENTRY_PLANS, RewriteResult, rewrite

__all__ = [
    "ENTRY_PLANS",
    "BarePosts",
    "InvalidOptions",
    "Options",
    "RewriteResult",
    "agent_bare_posts",
    "all_valid_options",
    "rewrite",
]
