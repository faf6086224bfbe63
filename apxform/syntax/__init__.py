"""Parse, represent and print Jason AgentSpeak."""
