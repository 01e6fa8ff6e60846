"""greenwave: train traffic-light controllers with deep reinforcement learning."""

__all__ = ["client", "env"]
