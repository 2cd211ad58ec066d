"""The REST gateway, phone webhooks, notifications and the operator page."""
