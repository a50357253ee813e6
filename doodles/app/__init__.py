"""doodles.app"""
