"""The searches: termination time (question 2), minimum pitch (question 3) and speed limit (question 5)."""
