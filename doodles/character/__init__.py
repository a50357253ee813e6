"""doodles.character"""
