"""reservoir"""
